// PNG bytes of a frame, for a notebook to show it (droplab.Frame._repr_png_).
#include <pybind11/numpy.h>

#include "app/case/input_error.h"
#include "bindings.h"
#include "video/png_writer.h"

namespace droplab::python {

void BindPng(py::module_& m) {
  m.def(
      "_png",
      [](py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> image) {
        if (image.ndim() != 3 || (image.shape(2) != 3 && image.shape(2) != 4))
          throw InputError("png: expected an H x W x 3 or H x W x 4 array of uint8");
        const std::string png =
            EncodePng(static_cast<int>(image.shape(1)), static_cast<int>(image.shape(0)),
                      static_cast<int>(image.shape(2)), image.data());
        if (png.empty()) throw std::runtime_error("png: the image could not be encoded");
        return py::bytes(png);
      },
      py::arg("image"), "The PNG file's bytes of an H x W x 3 (or 4) uint8 image.");
}

}  // namespace droplab::python
