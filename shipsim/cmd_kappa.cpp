// shipsim kappa: the roll radius of gyration kappa from a ship's particulars (Nasu 1991; MODELS.md section
// 3), for one ship from options or for a fleet from a CSV table laid out like
// hydro/data/nasu_car_ferries.csv.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common/file.hpp"
#include "common/format.hpp"
#include "hydro/csv.hpp"
#include "hydro/kappa.hpp"
#include "hydro/nasu_hull.hpp"
#include "hydro/roll.hpp"

namespace shipsim {
namespace {

const char* const kUsage =
    "usage: shipsim kappa --method M [particulars] [--GM m] [--json]\n"
    "       shipsim kappa --method M --csv FILE [--out OUT.csv] [--ship-type T]\n"
    "\n"
    "Estimates the roll radius of gyration kappa (including added inertia) and prints kappa/B, kappa in m\n"
    "and, with --GM, the natural roll period T_R = 2 pi kappa / sqrt(g GM).\n"
    "\n"
    "methods and the particulars they need (lengths in m):\n"
    "  imo             IMO A.562: --L --B and the condition draft\n"
    "  kato            Kato (a reconstruction of a garbled transcription): --L --B --D --Cb --Cu, the "
    "condition\n"
    "                  draft, optional --A (superstructure lateral area, m^2) and --ship-type\n"
    "                  passenger-cargo|tanker|bonito-tuna|whaler (default passenger-cargo)\n"
    "  nasu-ferry      Nasu (4-1), car ferries: --B --super-kappa-over-B-sq, the condition draft and either\n"
    "                  --hull-kappa-over-B-sq or the hull particulars (--L --D --d --Cb --Cw --Cm) for the "
    "shell\n"
    "  nasu-passenger  Nasu (4-2), passenger ships: --L --B and the condition draft\n"
    "  hull-shell      Nasu's thin-shell main hull alone (kappa_h/B): --L --B --D --d --Cb --Cw --Cm at the\n"
    "                  designed draft d\n"
    "The condition draft is --test-d when given, else --d. C_b, C_w, C_m are at the designed draft --d.\n"
    "\n"
    "options:\n"
    "  --json         print one JSON object (kappa_over_B, kappa_over_B_sq, kappa_m, roll_period_s and, for\n"
    "                 hull-shell, n, r, B_bt_m, C_wb, C_bD, C_wD, C_mD, KG_h_m, kappa_h_over_B_sq)\n"
    "  --csv FILE     evaluate every row of FILE; columns L_m B_m D_m d_m Cb Cw Cm test_d_m Cu A_m2 GM_m\n"
    "                 hull_kappa_over_B_sq super_kappa_over_B_sq as the method needs; where the measured\n"
    "                 kappa_over_B_sq (hull-shell: hull_kappa_over_B_sq) exists, the relative error in\n"
    "                 (kappa/B)^2 is listed and the output ends with mean_abs_rel_error=... "
    "max_abs_rel_error=...\n"
    "  --out FILE     write the fleet CSV to FILE (whole or not at all) instead of stdout\n"
    "\n"
    "exit codes: 0 ok, 2 bad arguments or input (the message names the option, file, line or column).\n";

enum class Method { kImo, kKato, kNasuFerry, kNasuPassenger, kHullShell };

Method parse_method(const std::string& text) {
  if (text == "imo") return Method::kImo;
  if (text == "kato") return Method::kKato;
  if (text == "nasu-ferry") return Method::kNasuFerry;
  if (text == "nasu-passenger") return Method::kNasuPassenger;
  if (text == "hull-shell") return Method::kHullShell;
  throw UsageError("option --method expects imo|kato|nasu-ferry|nasu-passenger|hull-shell, got '" + text +
                   "'");
}

hydro::KatoShipType parse_ship_type(const std::string& text) {
  if (text == "passenger-cargo") return hydro::KatoShipType::kPassengerCargo;
  if (text == "tanker") return hydro::KatoShipType::kTanker;
  if (text == "bonito-tuna") return hydro::KatoShipType::kBonitoTunaFishing;
  if (text == "whaler") return hydro::KatoShipType::kWhaler;
  throw UsageError("option --ship-type expects passenger-cargo|tanker|bonito-tuna|whaler, got '" + text +
                   "'");
}

// The particulars, each with its option name and its CSV column name.
enum Field { kL, kB, kD, kDraft, kCb, kCw, kCm, kTestDraft, kHullSq, kSuperSq, kCu, kA, kGM, kFieldCount };
struct FieldName {
  const char* option;
  const char* column;
};
constexpr std::array<FieldName, kFieldCount> kFields = {{{"L", "L_m"},
                                                         {"B", "B_m"},
                                                         {"D", "D_m"},
                                                         {"d", "d_m"},
                                                         {"Cb", "Cb"},
                                                         {"Cw", "Cw"},
                                                         {"Cm", "Cm"},
                                                         {"test-d", "test_d_m"},
                                                         {"hull-kappa-over-B-sq", "hull_kappa_over_B_sq"},
                                                         {"super-kappa-over-B-sq", "super_kappa_over_B_sq"},
                                                         {"Cu", "Cu"},
                                                         {"A", "A_m2"},
                                                         {"GM", "GM_m"}}};

// Where the particulars come from: the command line or one CSV row. missing() throws the right message.
class Source {
 public:
  virtual ~Source() = default;
  virtual std::optional<double> get(Field field) const = 0;
  // The error to throw when a needed value is absent.
  virtual std::exception_ptr missing(Field field, const char* method) const = 0;
  double need(Field field, const char* method) const {
    if (auto value = get(field)) return *value;
    std::rethrow_exception(missing(field, method));
  }
};

class OptionSource : public Source {
 public:
  explicit OptionSource(const Args& args) : args_(args) {}
  std::optional<double> get(Field field) const override { return args_.number(kFields[field].option); }
  std::exception_ptr missing(Field field, const char* method) const override {
    return std::make_exception_ptr(UsageError(std::string("option --") + kFields[field].option +
                                              " is required by --method " + method + " (a number)"));
  }

 private:
  const Args& args_;
};

class RowSource : public Source {
 public:
  RowSource(const hydro::CsvTable& table, std::size_t row) : table_(table), row_(row) {}
  std::optional<double> get(Field field) const override {
    const auto column = table_.find_column(kFields[field].column);
    if (!column) return std::nullopt;
    return table_.number(row_, *column);
  }
  std::exception_ptr missing(Field field, const char* method) const override {
    return std::make_exception_ptr(hydro::CsvError(table_.source_name() + ": missing column '" +
                                                   kFields[field].column + "' (needed by --method " + method +
                                                   ")"));
  }

 private:
  const hydro::CsvTable& table_;
  std::size_t row_;
};

const char* method_name(Method method) {
  switch (method) {
    case Method::kImo:
      return "imo";
    case Method::kKato:
      return "kato";
    case Method::kNasuFerry:
      return "nasu-ferry";
    case Method::kNasuPassenger:
      return "nasu-passenger";
    case Method::kHullShell:
      return "hull-shell";
  }
  return "?";
}

struct Estimate {
  double kappa_over_B_sq = 0;
  double breadth_m = 0;
  std::optional<hydro::NasuHullForm> form;  // hull-shell, and nasu-ferry when the hull was computed
  std::optional<hydro::NasuShellProperties> shell;
};

// The thin-shell hull from the particulars at the designed draft.
void fit_shell(const Source& source, const char* method, Estimate& out) {
  const hydro::NasuHullParticulars p{source.need(kL, method),  source.need(kB, method),
                                     source.need(kD, method),  source.need(kDraft, method),
                                     source.need(kCb, method), source.need(kCw, method),
                                     source.need(kCm, method)};
  out.form = hydro::NasuHullForm::from_particulars(p);
  out.shell = hydro::nasu_thin_shell(*out.form);
}

// Evaluates one ship. hydro's own range checks throw std::invalid_argument / std::domain_error.
Estimate estimate(Method method, const Source& source, hydro::KatoShipType ship_type) {
  const char* name = method_name(method);
  Estimate out;
  out.breadth_m = source.need(kB, name);
  // The draft of the loading condition: the test draft when given, else the designed draft.
  const auto condition_draft = [&] {
    if (auto test = source.get(kTestDraft)) return *test;
    return source.need(kDraft, name);
  };
  switch (method) {
    case Method::kImo: {
      const double k = hydro::kappa_over_B_imo(source.need(kL, name), out.breadth_m, condition_draft());
      out.kappa_over_B_sq = k * k;
      break;
    }
    case Method::kKato: {
      hydro::KatoInputs in;
      in.length_pp_m = source.need(kL, name);
      in.breadth_m = out.breadth_m;
      in.depth_m = source.need(kD, name);
      in.draft_m = condition_draft();
      in.block_coefficient = source.need(kCb, name);
      in.upper_deck_area_coefficient = source.need(kCu, name);
      in.superstructure_lateral_area_m2 = source.get(kA).value_or(0.0);
      in.ship_type = ship_type;
      out.kappa_over_B_sq = hydro::kappa_over_B_kato_sq(in);
      break;
    }
    case Method::kNasuFerry: {
      double hull_sq = 0;
      if (auto given = source.get(kHullSq)) {
        hull_sq = *given;
      } else {
        fit_shell(source, name, out);
        hull_sq = out.shell->kappa_over_B_sq;
      }
      out.kappa_over_B_sq = hydro::kappa_over_B_nasu_ferry_sq(hull_sq, source.need(kSuperSq, name),
                                                              out.breadth_m, condition_draft());
      break;
    }
    case Method::kNasuPassenger:
      out.kappa_over_B_sq =
          hydro::kappa_over_B_nasu_passenger_sq(source.need(kL, name), out.breadth_m, condition_draft());
      break;
    case Method::kHullShell:
      fit_shell(source, name, out);
      out.kappa_over_B_sq = out.shell->kappa_over_B_sq;
      break;
  }
  if (!(out.kappa_over_B_sq > 0)) {
    throw std::domain_error("(kappa/B)^2 = " + std::to_string(out.kappa_over_B_sq) +
                            " <= 0: the particulars are outside the estimator's range");
  }
  return out;
}

std::string format(double value) { return common::format_g(value, 6); }

int run_fleet(Method method, const Args& args, hydro::KatoShipType ship_type) {
  const std::string path = args.required_text("csv");
  hydro::CsvTable table;
  try {
    table = hydro::CsvTable::read_file(path);
  } catch (const hydro::CsvError& error) {
    throw UsageError(error.what());
  }
  const std::string measured_column =
      method == Method::kHullShell ? "hull_kappa_over_B_sq" : "kappa_over_B_sq";
  const auto measured_index = table.find_column(measured_column);
  const auto id_index = table.find_column("no");

  std::ostringstream out;
  out << "ship,kappa_over_B_sq,kappa_over_B";
  if (method == Method::kHullShell) out << ",KG_h_m,form_clamped";
  if (measured_index) out << ",measured_kappa_over_B_sq,rel_error";
  out << "\n";
  double sum_error = 0, worst_error = 0;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    try {
      const RowSource source(table, row);
      const Estimate e = estimate(method, source, ship_type);
      out << (id_index ? table.cell(row, *id_index) : std::to_string(row + 1)) << ','
          << format(e.kappa_over_B_sq) << ',' << format(std::sqrt(e.kappa_over_B_sq));
      if (method == Method::kHullShell) {
        out << ',' << format(e.shell->kg_m) << ',' << (e.form->validity().ok() ? 0 : 1);
      }
      if (measured_index) {
        const double measured = table.number(row, *measured_index);
        if (!(measured > 0)) {
          throw hydro::CsvError(path + ":" + std::to_string(table.line_of(row)) + ": column '" +
                                measured_column + "': expected a number > 0, got '" +
                                table.cell(row, *measured_index) + "'");
        }
        const double error = e.kappa_over_B_sq / measured - 1.0;
        sum_error += std::abs(error);
        worst_error = std::max(worst_error, std::abs(error));
        out << ',' << format(measured) << ',' << format(error);
      }
      out << "\n";
    } catch (const hydro::CsvError& error) {
      throw UsageError(error.what());
    } catch (const std::invalid_argument& error) {
      throw UsageError(path + ":" + std::to_string(table.line_of(row)) + ": " + error.what());
    } catch (const std::domain_error& error) {
      throw UsageError(path + ":" + std::to_string(table.line_of(row)) + ": " + error.what());
    }
  }
  if (measured_index && table.row_count() > 0) {
    out << "mean_abs_rel_error=" << format(sum_error / static_cast<double>(table.row_count()))
        << " max_abs_rel_error=" << format(worst_error) << "\n";
  } else {
    out << "mean_abs_rel_error=NA max_abs_rel_error=NA\n";
  }
  if (auto out_path = args.text("out")) {
    common::write_file_atomically(*out_path, out.str());
  } else {
    std::cout << out.str();
  }
  return kExitOk;
}

int run_single(Method method, const Args& args, hydro::KatoShipType ship_type) {
  // Every number given must be finite; dimensions and GM must be > 0 (names the option otherwise).
  for (const auto& field : kFields) {
    const std::string option = field.option;
    if (option == "A" || option == "super-kappa-over-B-sq") {
      if (auto a = args.number(option); a && *a < 0) {
        throw UsageError("option --" + option + " expects a number >= 0, got '" + *args.text(option) + "'");
      }
    } else {
      (void)args.positive(option);
    }
  }
  if (args.has("out")) throw UsageError("option --out needs --csv");
  const OptionSource source(args);
  Estimate e;
  try {
    e = estimate(method, source, ship_type);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  } catch (const std::domain_error& error) {
    throw UsageError(error.what());
  }
  const double kappa_over_B = std::sqrt(e.kappa_over_B_sq);
  const double kappa_m = kappa_over_B * e.breadth_m;
  const std::optional<double> gm_m = args.number("GM");
  const double period_s = gm_m ? hydro::roll_period_s(kappa_m, *gm_m) : 0.0;

  if (args.flag("json")) {
    nlohmann::json j;
    j["method"] = method_name(method);
    j["kappa_over_B"] = kappa_over_B;
    j["kappa_over_B_sq"] = e.kappa_over_B_sq;
    j["kappa_m"] = kappa_m;
    j["roll_period_s"] = gm_m ? nlohmann::json(period_s) : nlohmann::json(nullptr);
    if (gm_m) j["GM_m"] = *gm_m;
    if (e.form) {
      const hydro::NasuHullForm& f = *e.form;
      j["n"] = f.deck_exponent_n();
      j["r"] = f.bottom_exponent_r();
      j["B_bt_m"] = f.keel_breadth_m();
      j["C_wb"] = f.bottom_coefficient();
      j["C_bD"] = f.block_coefficient_deck();
      j["C_wD"] = f.waterplane_coefficient_deck();
      j["C_mD"] = f.midship_coefficient_deck();
      j["KG_h_m"] = e.shell->kg_m;
      j["kappa_h_over_B_sq"] = e.shell->kappa_over_B_sq;
      j["form_valid"] = f.validity().ok();
      if (!f.validity().ok()) j["form_warning"] = f.validity().message;
    }
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << "method: " << method_name(method) << "\n"
            << "kappa/B = " << format(kappa_over_B) << "\n"
            << "(kappa/B)^2 = " << format(e.kappa_over_B_sq) << "\n"
            << "kappa = " << format(kappa_m) << " m\n";
  if (gm_m) std::cout << "roll period T_R = " << format(period_s) << " s (GM " << format(*gm_m) << " m)\n";
  if (e.form) {
    const hydro::NasuHullForm& f = *e.form;
    std::cout << "hull form: C_bD " << format(f.block_coefficient_deck()) << ", C_wD "
              << format(f.waterplane_coefficient_deck()) << ", C_mD " << format(f.midship_coefficient_deck())
              << ", n " << format(f.deck_exponent_n()) << ", B_bt " << format(f.keel_breadth_m())
              << " m, C_wb " << format(f.bottom_coefficient()) << ", r " << format(f.bottom_exponent_r())
              << "\n"
              << "thin shell: KG_h " << format(e.shell->kg_m) << " m, (kappa_h/B)^2 "
              << format(e.shell->kappa_over_B_sq) << "\n";
    if (!f.validity().ok())
      std::cerr << "shipsim kappa: warning: hull form fallback: " << f.validity().message << "\n";
  }
  return kExitOk;
}

int run_kappa(const std::vector<std::string>& arguments) {
  std::vector<std::string> value_options = {"method", "csv", "out", "ship-type"};
  for (const auto& field : kFields) value_options.emplace_back(field.option);
  const Args args(arguments, value_options, {"json"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const Method method = parse_method(args.required_text("method"));
  const hydro::KatoShipType ship_type = parse_ship_type(args.text("ship-type").value_or("passenger-cargo"));
  if (args.has("csv")) {
    if (args.flag("json")) throw UsageError("option --json cannot be combined with --csv");
    for (const auto& field : kFields) {
      if (args.has(field.option)) {
        throw UsageError(std::string("option --") + field.option +
                         " cannot be combined with --csv (the table's column " + field.column +
                         " supplies it)");
      }
    }
    return run_fleet(method, args, ship_type);
  }
  return run_single(method, args, ship_type);
}

const bool registered = register_command(
    {"kappa", "roll radius of gyration kappa (IMO, Kato, Nasu) and the roll period", kUsage, &run_kappa});

}  // namespace
}  // namespace shipsim
