#include "app/study/validation_rows.hpp"

namespace bubblebed {

const Named<ValidationRow> kValidationRows[11] = {
    {"default", {"the paper's model", "", "the paper's parameters (docs/model.md)"}},
    {"porosity_min_0.40",
     {"the emulsion's permeability", "--porosity_min 0.40",
      "the floor at a random packing's porosity: Ergun at 0.40 gives Wen & Yu's U_mf of 0.51 "
      "m/s for these particles, the paper's 0.475 gives 0.74 m/s"}},
    {"beetstra",
     {"the emulsion's permeability", "--grid_drag beetstra",
      "Beetstra, van der Hoef & Kuipers, AIChE J. 53 (2007) 489"}},
    {"koch_hill",
     {"the emulsion's permeability", "--grid_drag koch_hill",
      "Hill, Koch & Ladd, J. Fluid Mech. 448 (2001) 213 and 243"}},
    {"di_felice",
     {"the emulsion's permeability", "--particle_drag di_felice",
      "Di Felice, Int. J. Multiphase Flow 20 (1994) 153"}},
    {"layer",
     {"the emulsion's permeability", "--porosity_transform layer",
      "the discs as spheres in a layer one diameter deep"}},
    {"plenum_1l",
     {"the air supply", "--plenum_volume 1e-3 --distributor_resistance 210",
      "a 1 L plenum (not given by the experiment); a plate dropping 0.3 of the bed's 640 Pa at "
      "0.9 m/s (Kunii & Levenspiel, Fluidization Engineering, 1991, ch. 4: 0.2-0.4)"}},
    {"plenum_5l",
     {"the air supply", "--plenum_volume 5e-3 --distributor_resistance 210",
      "a 5 L plenum, the plate as above; the bed on the plenum's gas resonates near 2.8 Hz"}},
    {"plenum_1l_r70",
     {"the air supply", "--plenum_volume 1e-3 --distributor_resistance 70",
      "the 1 L plenum on a plate dropping 0.1 of the bed's weight at 0.9 m/s, a porous plate of "
      "low resistance: the map's other corner"}},
    {"plenum_5l_r70",
     {"the air supply", "--plenum_volume 5e-3 --distributor_resistance 70",
      "the 5 L plenum on that plate"}},
    {"packed_height",
     {"the inventory", "--particle_count 3090",
      "the discs whose monolayer packs to the experiment's packed height, 39 g at a random loose "
      "packing of 0.60 (0.0785 m), at the discs' random close packing of 0.82 (Berryman, Phys. "
      "Rev. A 27 (1983) 1053)"}},
};

std::vector<const Named<ValidationRow>*> validation_rows(const std::string& option,
                                                         const std::string& list) {
  return entries_named(kValidationRows, option, list);
}

}  // namespace bubblebed
