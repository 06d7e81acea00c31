#include "app/case/parameter_table.h"

#include <sstream>

#include "engine/params.h"

namespace droplab {

const std::vector<KeySpec>& CaseKeys() {
  static const std::vector<KeySpec> keys = [] {
    using K = KeyType;
    std::vector<KeySpec> k = {
        {"domain.x_min", K::kNumber, "m", "required",
         "left edge of the fluid box (walls lie outside it)"},
        {"domain.x_max", K::kNumber, "m", "required", "right edge of the fluid box"},
        {"domain.y_min", K::kNumber, "m", "required", "bottom edge of the fluid box"},
        {"domain.y_max", K::kNumber, "m", "required", "top edge of the fluid box"},
        {"domain.periodic_x", K::kBool, "", "false", "periodic in x (no left or right wall then)"},
        {"domain.periodic_y", K::kBool, "", "false", "periodic in y (no bottom or top wall then)"},
    };
    for (const char* side : kSideNames) {
      const std::string s = side;
      k.push_back(
          {"walls." + s + ".layers", K::kInteger, "", "required if the wall exists",
           "rows of wall particles, each dx thick; together at least the kernel support 2h. "
           "Leave the [walls." +
               s + "] table out for an open (or periodic) side"});
      k.push_back({"walls." + s + ".contact_angle", K::kNumber, "deg", "surface.contact_angle",
                   "static contact angle of this wall, through the main phase, in (0, 180)"});
    }
    const std::vector<KeySpec> rest = {
        {"phases[].name", K::kString, "", "required",
         "name used by fill, events and surface.main_phase"},
        {"phases[].density", K::kNumber, "kg/m^3", "required", "rest density, > 0"},
        {"phases[].viscosity", K::kNumber, "Pa s", "required", "dynamic viscosity, > 0"},
        {"fill[].phase", K::kString, "", "required",
         "phase given to the lattice cells inside the region; later regions override earlier ones, "
         "cells in none stay empty"},
        {"fill[].shape", K::kString, "", "required", "\"rectangle\", \"circle\" or \"ellipse\""},
        {"fill[].x_min", K::kNumber, "m", "required for a rectangle",
         "rectangle left edge (likewise x_max, y_min, y_max)"},
        {"fill[].x_max", K::kNumber, "m", "required for a rectangle", "rectangle right edge"},
        {"fill[].y_min", K::kNumber, "m", "required for a rectangle", "rectangle bottom edge"},
        {"fill[].y_max", K::kNumber, "m", "required for a rectangle", "rectangle top edge"},
        {"fill[].centre_x", K::kNumber, "m", "required for a circle or ellipse", "centre x"},
        {"fill[].centre_y", K::kNumber, "m", "required for a circle or ellipse", "centre y"},
        {"fill[].radius", K::kNumber, "m", "required for a circle", "radius, > 0"},
        {"fill[].radius_x", K::kNumber, "m", "required for an ellipse", "semi-axis along x, > 0"},
        {"fill[].radius_y", K::kNumber, "m", "required for an ellipse", "semi-axis along y, > 0"},
        {"surface.sigma", K::kNumber, "N/m", "required", "interfacial tension, > 0"},
        {"surface.contact_angle", K::kNumber, "deg", "required",
         "default static contact angle of every wall, through the main phase, in (0, 180)"},
        {"surface.turned_depth", K::kNumber, "dx", "1",
         "contact-line fluid particles closer than this to a wall get the contact-angle normal: 1 "
         "turns the first fluid layer only, 3 (= 2h / dx) all within 2h as in METHOD.md, 0 none "
         "(the wall particles are turned too when surface.curvature_from_walls)"},
        {"surface.curvature_from_walls", K::kBool, "", "false",
         "true sums the wall particles' contact-angle normals into the curvature of the fluid near "
         "the wall, as METHOD.md does; false leaves them out (README, Where the method differs)"},
        {"surface.wall_colour", K::kString, "", "\"contact_angle\"",
         "how wall particles get their colour: \"contact_angle\" continues the interface into the "
         "wall at the contact angle, \"normal\" copies the first fluid layer in front (the paper)"},
        {"surface.main_phase", K::kString, "", "required",
         "the phase with colour 1; contact angles are measured through it"},
        {"particles.dx", K::kNumber, "m", "required", "initial lattice spacing, > 0"},
        {"particles.h_over_dx", K::kNumber, "", "1.5", "smoothing length over dx, in [1, 3]"},
        {"time.end", K::kNumber, "s", "required", "simulated time at which the run stops, > 0"},
        {"time.output_interval", K::kNumber, "s", "required",
         "interval of the rows of series.csv, > 0"},
        {"eos.sound_speed", K::kNumber, "m/s", "10 v_max",
         "artificial sound speed c0; left out, v_max is the larger of the capillary speed "
         "sqrt(sigma / (rho_min L)) (L: smallest circle or ellipse radius, else the box width) and "
         "the events' peak speeds"},
        {"eos.background_pressure", K::kNumber, "Pa", "0",
         "constant added to the Tait pressure, >= 0; keeps the pressures positive where the case's "
         "own are smaller than the acoustic noise (the tank), so that the particles stay ordered; "
         "it also resists contact-line motion, so keep it small"},
        {"gravity.x", K::kNumber, "m/s^2", "0", "body acceleration, x"},
        {"gravity.y", K::kNumber, "m/s^2", "0", "body acceleration, y"},
        {"damping.rate", K::kNumber, "1/s", "0",
         "velocity drag -rate v that speeds up the approach to equilibrium; 0 is off"},
        {"damping.until", K::kNumber, "s", "time.end", "the drag acts while t < until"},
        {"events[].time", K::kNumber, "s", "required", "when the event happens"},
        {"events[].kind", K::kString, "", "required",
         "\"shear_flow\": set V_x = D y (l - y) on a phase, y from domain.y_min"},
        {"events[].phase", K::kString, "", "required", "phase whose particles get the velocity"},
        {"events[].peak_speed", K::kNumber, "m/s", "required", "V_x at y = l / 2"},
        {"events[].height", K::kNumber, "m", "required", "l, the height of the profile, > 0"},
        {"diagnostics.kind", K::kString, "", "\"none\"",
         "\"meniscus\" (tank: rise_left, rise_right, level_centre), \"drop\" (drop on the bottom "
         "wall: contact_length, angle_left, angle_right, height, centroid_x, centroid_y) or "
         "\"none\""},
        {"diagnostics.level", K::kNumber, "m", "required for a meniscus",
         "initial interface height the meniscus columns are measured from"},
        {"limits.memory_gb", K::kNumber, "GB", "half the machine's memory",
         "a case whose particles and neighbour lists are estimated to need more is refused before "
         "anything is allocated (droplab check prints the estimate)"},
        {"diagnostics.equilibrium_fraction", K::kNumber, "", "0.2",
         "last part of the run averaged into summary.json's equilibrium, in (0, 1]"},
    };
    k.insert(k.end(), rest.begin(), rest.end());
    return k;
  }();
  return keys;
}

std::string CaseKeysMarkdown() {
  static const char* kTypeNames[] = {"number", "integer", "boolean", "string"};
  std::ostringstream out;
  out << "| key | type | unit | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const KeySpec& k : CaseKeys())
    out << "| `" << k.path << "` | " << kTypeNames[static_cast<int>(k.type)] << " | " << k.unit
        << " | " << k.default_text << " | " << k.description << " |\n";
  return out.str();
}

}  // namespace droplab
