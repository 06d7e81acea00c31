#pragma once
// What a recorded frame shows, from the words a user gives (droplab record's --mode, --style,
// --overlay, --size and --zoom; the Python module's frame and record): checked, with a message
// naming the option and what it accepts.
#include <optional>
#include <string>

#include "app/case/parameter_table.h"
#include "render/view.h"

namespace droplab {

class Solver;

struct Look {
  std::string mode = "phase", style = "particles", overlays = "interface,caption";
  int width = 1280, height = 720;
};

// The view of case `c` (its name and walls in the caption); throws InputError naming --mode,
// --style, --overlay or --size.
View RecordView(const Look& look, const Case& c);

// Throws InputError unless `zoom` lies inside the domain and its walls.
void CheckZoom(const WorldRect& zoom, const Solver& solver);

}  // namespace droplab
