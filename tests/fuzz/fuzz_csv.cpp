// Fuzz target: the CSV table reader and the derivative-table loader (hydro/csv.hpp, hydro/derivatives.hpp).

#include <optional>

#include "fuzz_targets.hpp"
#include "hydro/csv.hpp"
#include "hydro/derivatives.hpp"

namespace shipsim_fuzz {

Result fuzz_csv(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hydro::CsvTable table = hydro::CsvTable::parse(text, "fuzz.csv");
    for (std::size_t row = 0; row < table.row_count(); ++row) {
      for (std::size_t column = 0; column < table.columns().size(); ++column) {
        try {
          (void)table.number(row, column);
        } catch (const hydro::CsvError&) {
        }
      }
      (void)table.line_of(row);
    }
  } catch (const hydro::CsvError&) {
  }
  (void)hydro::stated_rudder_sign(text);
  Result result;
  for (const std::optional<hydro::RudderSign> sign :
       {std::optional<hydro::RudderSign>{}, std::optional{hydro::RudderSign::kPortPositive},
        std::optional{hydro::RudderSign::kStarboardPositive}}) {
    try {
      (void)hydro::parse_derivatives(text, "fuzz.csv", sign);
      if (!sign) result.outcome = Outcome::kAccepted;
    } catch (const hydro::CsvError& error) {
      if (!sign) result.message = error.what();
    }
  }
  return result;
}

}  // namespace shipsim_fuzz

#ifdef SHIPSIM_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)shipsim_fuzz::fuzz_csv(data, size);
  return 0;
}
#endif
