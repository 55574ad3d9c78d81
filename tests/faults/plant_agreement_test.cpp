// The two plants closed loop over the whole catalog: every study flown by dob and bs in the Bullet
// plant and in the independent reference plant (RK4, exact rotor lag, its own rotor curves, mass
// properties and floor), the same faults, seeds and rates. The reference is the fast plant of the
// sweeps (`plant: reference`), so it must tell the same story: the traces stay within 1 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "paper_catalog.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {
namespace {

plant::FlightResult fly_on(const Scenario& s, std::string_view controller, plant::PlantKind kind) {
  plant::FlightModel config = make_flight_model(s);
  config.plant = kind;
  core::ControllerPair pair = core::make_controller(controller, core::default_gains(controller), config.vehicle);
  return plant::fly(config, *pair.position, *pair.attitude);
}

/// Bullet integrates by semi-implicit Euler (first order), the reference by RK4 with the same
/// loads held over each 1 ms step; the loop corrects their difference instead of letting it grow.
/// Tolerance 1 mm in position and 5 mrad in attitude for every flight. Flights that start in the
/// air: measured at most 6.7e-4 m (fig7c dob) and 3.3e-3 rad. Flights that start on the ground
/// (fig10a-c, fig12, no-payload) hold the step's start, 5 cm, for 1 s; without a payload (fig12,
/// no-payload) the commanded thrust crosses the weight with the mocap noise (5.07-5.58 N against
/// m g = 5.37 N): near the weight the attitude loop's torque tips the box onto an edge, it lifts off
/// and hops up to 8 mm. Both plants answer with a box on the floor: Bullet's box-box contact, the
/// reference's own corners with Coulomb friction (plant/src/floor_contact.cpp). Measured at most
/// 6.73e-4 m (no-payload dob and bs, at 1.22 s in the climb after the step, where the air flights
/// differ most too; before the step 4.9e-4 m, no-payload bs), fig12 5.6e-4 m, fig10a-c 6.1e-4 m,
/// and 2.1e-3 rad (no-payload dob, fig12 dob); with the old sticking floor (velocity and rates zeroed,
/// level) no-payload was 5.5e-3 m and 25e-3 rad off and fig12 1.5e-3 m.
TEST(PlantAgreement, EveryCatalogFlightWithinOneMillimetre) {
  double worst_air_m = 0.0, worst_ground_m = 0.0;
  const std::vector<Scenario> catalog = load_catalog(QUADFAULT_CATALOG_DIR);
  ASSERT_EQ(catalog.size(), testing::kPaperStudies);
  for (const Scenario& s : catalog) {
    for (const char* controller : {"dob", "bs"}) {
      SCOPED_TRACE(s.name + " " + controller);
      const plant::FlightResult bullet = fly_on(s, controller, plant::PlantKind::bullet);
      const plant::FlightResult reference = fly_on(s, controller, plant::PlantKind::reference);
      ASSERT_EQ(bullet.outcome, plant::FlightOutcome::completed) << bullet.message;
      ASSERT_EQ(reference.outcome, plant::FlightOutcome::completed) << reference.message;
      ASSERT_EQ(bullet.trace.size(), reference.trace.size());
      double pos_W_m = 0.0, att_rad = 0.0;
      for (std::size_t i = 0; i < bullet.trace.size(); ++i) {
        pos_W_m = std::max(pos_W_m, (bullet.trace[i].pos_W_m - reference.trace[i].pos_W_m).norm());
        att_rad = std::max(att_rad, (bullet.trace[i].euler_rad - reference.trace[i].euler_rad).cwiseAbs().maxCoeff());
      }
      std::printf("%-10s %-3s max |d pos| %.3e m, max |d euler| %.3e rad\n", s.name.c_str(), controller, pos_W_m,
                  att_rad);
      double& worst_m = s.initial.on_ground ? worst_ground_m : worst_air_m;
      worst_m = std::max(worst_m, pos_W_m);
      EXPECT_LT(pos_W_m, 1e-3);
      EXPECT_LT(att_rad, 5e-3);
    }
  }
  std::printf("largest position difference: %.3e m in the air, %.3e m from the ground\n", worst_air_m, worst_ground_m);
}

}  // namespace
}  // namespace quadfault::faults
