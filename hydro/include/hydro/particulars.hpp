#pragma once
// The main particulars of a ship, in one struct that every model needing them builds on (the manoeuvring
// model's ship, the wall effect, squat): a scene's ship gives them once (engine::ShipConfig::particulars()).
// SI; the draft and the coefficients are those of the loading condition.

namespace hydro {

struct ShipParticulars {
  double length_m = 0;                // L between perpendiculars (m)
  double beam_m = 0;                  // moulded breadth B (m)
  double draft_m = 0;                 // mean draft d (m)
  double depth_m = 0;                 // moulded depth D to the upper deck (m); 0 where a model needs none
  double block_coefficient = 0;       // C_b at d (-); 0 where a model needs none
  double waterplane_coefficient = 0;  // C_w at d (-)
  double midship_coefficient = 0;     // C_m at d (-)
};

}  // namespace hydro
