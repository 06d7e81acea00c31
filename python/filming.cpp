// Frames and films of a simulation, drawn by the offscreen renderer as `droplab record` draws
// them: the same view from the same words, the same renderer, the same writers, frames at the
// same times.
#include <filesystem>

#include "app/case/case_file.h"
#include "app/case/input_error.h"
#include "engine/snapshot.h"
#include "render/frame_renderer.h"
#include "simulation.h"
#include "video/mp4_writer.h"
#include "video/png_writer.h"

namespace droplab::python {
namespace {

void CheckSize(int width, int height, bool even) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw InputError("size: expected a width and a height of 1 to 8192 pixels");
  if (even && (width % 2 || height % 2))
    throw InputError("size: an MP4 needs an even width and height");
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

FrameRenderer& Simulation::RendererOf(int width, int height) {
  if (!renderer_ || renderer_size_[0] != width || renderer_size_[1] != height) {
    std::string error;
    renderer_ = FrameRenderer::Create(width, height, &error);
    if (!renderer_) throw InputError("renderer: " + error);
    renderer_size_ = {width, height};
  }
  return *renderer_;
}

View Simulation::ViewOf(const Look& look, std::optional<WorldRect> zoom) const {
  View view = RecordView(look, Current());  // the caption says the angles as they are now
  if (zoom) {
    CheckZoom(*zoom, *solver_);
    view.zoom = zoom;
  }
  return view;
}

py::array_t<std::uint8_t> Simulation::Frame(const Look& look, std::optional<WorldRect> zoom) {
  CheckIdle();
  CheckSize(look.width, look.height, false);
  const View view = ViewOf(look, zoom);
  const droplab::Frame f = RendererOf(look.width, look.height).Render(TakeSnapshot(*solver_), view);
  py::array_t<std::uint8_t> rgb({f.height, f.width, 3});
  std::uint8_t* out = rgb.mutable_data();
  for (size_t p = 0; p < static_cast<size_t>(f.width) * f.height; ++p)
    for (int c = 0; c < 3; ++c) out[3 * p + c] = f.rgba[4 * p + c];
  return rgb;
}

long long Simulation::Record(const Film& film) {
  Busy busy(*this);
  CheckUsable();
  const double until = film.until.value_or(case_.run.t_end);
  const double frame_dt = film.frame_dt.value_or(case_.run.output_interval);
  if (!(until > solver_->state().time) || !std::isfinite(until))
    throw InputError("until: expected a finite time after the simulation's, " +
                     ShowNumber(solver_->state().time) + " s");
  if (!(frame_dt > 0)) throw InputError("frame_dt: expected a positive time, s");
  CheckOutputInterval("frame_dt", frame_dt, solver_->limits());
  if (film.fps < 1 || film.fps > 240) throw InputError("fps: expected 1 to 240 frames a second");
  const bool mp4 = EndsWith(film.path, ".mp4");
  CheckSize(film.look.width, film.look.height, mp4);
  const View view = ViewOf(film.look, film.zoom);
  FrameRenderer& renderer = RendererOf(film.look.width, film.look.height);
  std::unique_ptr<Mp4Writer> movie;
  std::unique_ptr<PngSequenceWriter> pngs;
  std::error_code ec;
  const std::filesystem::path folder =
      mp4 ? std::filesystem::path(film.path).parent_path() : std::filesystem::path(film.path);
  if (!folder.empty()) std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(film.path + ": cannot create the folder: " + ec.message());
  if (mp4) {
    std::string error;
    movie = Mp4Writer::Open(film.path, film.look.width, film.look.height, film.fps, &error);
    if (!movie) throw InputError(film.path + ": " + error);
  } else {
    pngs = std::make_unique<PngSequenceWriter>(film.path, 1);
  }

  long long frames = 0;
  bool written = true;
  const auto shoot = [&] {
    droplab::Frame f = renderer.Render(TakeSnapshot(*solver_), view);
    if (movie) written = movie->Write(f.rgba) && written;
    if (pngs) pngs->Write(frames, f.width, f.height, std::move(f.rgba));
    ++frames;
  };
  UseThreads();
  RunDriver driver(*solver_, frame_dt, until);
  shoot();  // the first frame, at the start, as droplab record's
  const bool finished = StepUntil(driver, until, shoot);
  if (movie) written = movie->Close() && written;
  if (pngs) written = pngs->Finish() && written;
  if (!finished) throw py::error_already_set();  // Ctrl-C: the film is closed and plays
  if (!written) throw std::runtime_error(film.path + ": writing the frames failed");
  CheckUsable();
  return frames;
}

}  // namespace droplab::python
