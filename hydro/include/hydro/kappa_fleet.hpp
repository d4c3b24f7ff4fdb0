#pragma once
// The roll radius of gyration kappa of one ship by a named estimator (hydro/kappa.hpp, Nasu's thin shell of
// hydro/nasu_hull.hpp), and of a whole fleet read from a CSV table laid out like
// hydro/data/nasu_car_ferries.csv, with the relative error against the measured (kappa/B)^2 where the table
// gives it. `shipsim kappa` parses its options into these and prints the results.

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydro/csv.hpp"
#include "hydro/kappa.hpp"
#include "hydro/nasu_hull.hpp"

namespace hydro {

// The estimators: IMO A.562, Kato, Nasu (4-1) car ferries, Nasu (4-2) passenger ships, Nasu's thin-shell
// main hull alone.
enum class KappaMethod { kImo, kKato, kNasuFerry, kNasuPassenger, kHullShell };
// "imo", "kato", "nasu-ferry", "nasu-passenger", "hull-shell" (the names messages use).
const char* kappa_method_name(KappaMethod method);

// The particulars an estimator may need (each method needs a subset; see estimate_kappa).
enum class KappaInput {
  kLength,                    // L_pp (m)
  kBreadth,                   // moulded breadth B (m)
  kDepth,                     // moulded depth D (m)
  kDraft,                     // designed draft d (m); C_b, C_w, C_m are at it
  kBlockCoefficient,          // C_b
  kWaterplaneCoefficient,     // C_w
  kMidshipCoefficient,        // C_m
  kTestDraft,                 // draft of the loading condition (m); the designed draft when absent
  kHullKappaOverBSq,          // (kappa_h/B)^2 of the main hull, given (nasu-ferry computes it otherwise)
  kSuperKappaOverBSq,         // (kappa_s/B)^2 of the superstructure
  kUpperDeckAreaCoefficient,  // C_u (Kato)
  kSuperstructureAreaM2,      // A, lateral projected area of the superstructures (m^2; Kato, 0 when absent)
};
inline constexpr std::size_t kKappaInputCount =
    static_cast<std::size_t>(KappaInput::kSuperstructureAreaM2) + 1;
// The fleet table's column of each input: "L_m", "B_m", "D_m", "d_m", "Cb", "Cw", "Cm", "test_d_m",
// "hull_kappa_over_B_sq", "super_kappa_over_B_sq", "Cu", "A_m2".
const char* kappa_input_column(KappaInput input);

// Where an estimator reads a ship's particulars: get() is asked for each input the method needs, in turn,
// and returns nullopt for one not given. (A fleet row reads a cell only when asked, so a bad cell in a column
// the method does not use is no error.)
class KappaParticulars {
 public:
  virtual ~KappaParticulars() = default;
  virtual std::optional<double> get(KappaInput input) const = 0;
};

// Particulars held as values (one ship from the command line, a test).
class KappaValues final : public KappaParticulars {
 public:
  std::optional<double> get(KappaInput input) const override {
    return values_[static_cast<std::size_t>(input)];
  }
  KappaValues& set(KappaInput input, double value) {
    values_[static_cast<std::size_t>(input)] = value;
    return *this;
  }

 private:
  std::array<std::optional<double>, kKappaInputCount> values_;
};

// Thrown by estimate_kappa when the method needs an input that is not given; input() says which.
class KappaInputMissing : public std::runtime_error {
 public:
  KappaInputMissing(KappaInput input, KappaMethod method);
  KappaInput input() const { return input_; }
  KappaMethod method() const { return method_; }

 private:
  KappaInput input_;
  KappaMethod method_;
};

// One ship's estimate.
struct KappaEstimate {
  double kappa_over_B_sq = 0;  // (kappa/B)^2, > 0
  double breadth_m = 0;        // B (m)
  // Nasu's hull form and its thin shell: for hull-shell, and for nasu-ferry when (kappa_h/B)^2 was computed.
  std::optional<NasuHullForm> form;
  std::optional<NasuShellProperties> shell;
};

// Estimates kappa by `method` from the particulars (ship_type: Kato's factor). Throws KappaInputMissing for
// a needed input that is absent, std::invalid_argument / std::domain_error (hydro's range checks) for
// particulars outside the estimator's range, including a result (kappa/B)^2 <= 0.
KappaEstimate estimate_kappa(KappaMethod method, const KappaParticulars& particulars,
                             KatoShipType ship_type = KatoShipType::kPassengerCargo);

// One ship of a fleet table.
struct FleetShip {
  std::string id;  // the "no" column, else the 1-based row number
  KappaEstimate estimate;
  std::optional<double> measured_kappa_over_B_sq;  // where the table gives it
  std::optional<double> rel_error;                 // estimate / measured - 1
};

struct FleetKappa {
  // The measured column compared against: "hull_kappa_over_B_sq" for hull-shell, else "kappa_over_B_sq".
  std::string measured_column;
  bool has_measured = false;  // the table has that column
  std::vector<FleetShip> ships;
  // Over the ships, when has_measured and the table has rows.
  std::optional<double> mean_abs_rel_error, max_abs_rel_error;
};

// The column of the measured (kappa/B)^2 that `method`'s estimate is compared with.
std::string measured_kappa_column(KappaMethod method);

// Evaluates every row of the table (columns as kappa_input_column names them, "no" for the id). Throws
// CsvError naming the file, line and column for a missing column, a cell that is not a number, a measured
// value <= 0, or particulars outside the estimator's range ("FILE:LINE: <hydro's message>").
FleetKappa estimate_fleet_kappa(const CsvTable& table, KappaMethod method,
                                KatoShipType ship_type = KatoShipType::kPassengerCargo);

}  // namespace hydro
