#include "app/interactive/record_view.h"

#include "app/case/input_error.h"
#include "app/interactive/caption.h"
#include "engine/snapshot.h"
#include "engine/solver.h"
#include "render/frame_renderer.h"

namespace droplab {
namespace {

template <typename Names>
std::string List(const Names& names) {
  std::string list;
  for (const char* n : names) list += std::string(list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

View RecordView(const Look& look, const Case& c) {
  View view;
  if (!ParseColourMode(look.mode, view.mode))
    throw InputError("--mode: unknown mode '" + look.mode + "'; expected one of " +
                     List(kColourModeNames));
  if (!ParseRenderStyle(look.style, view.style))
    throw InputError("--style: unknown style '" + look.style + "'; expected one of " +
                     List(kRenderStyleNames));
  std::string bad;
  if (!ParseOverlays(look.overlays, view.overlays, bad))
    throw InputError("--overlay: unknown overlay '" + bad +
                     "'; expected a comma-separated list of " + List(kOverlayNames));
  view.width = look.width;
  view.height = look.height;
  view.case_name = c.name;
  SetCaption(view, c.params);
  return view;
}

void CheckZoom(const WorldRect& z, const Solver& solver) {
  const WorldRect d = DomainWithWalls(TakeSnapshot(solver));
  if (!(z.x1 > z.x0 && z.y1 > z.y0) || z.x0 < d.x0 || z.y0 < d.y0 || z.x1 > d.x1 || z.y1 > d.y1)
    throw InputError("--zoom: the rectangle must lie inside the domain and its walls, [" +
                     std::to_string(d.x0) + ", " + std::to_string(d.x1) + "] x [" +
                     std::to_string(d.y0) + ", " + std::to_string(d.y1) +
                     "] m, with X0 < X1, Y0 < Y1");
}

}  // namespace droplab
