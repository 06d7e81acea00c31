// droplab: the command line (app/cli/command_line.h; every command in README.md).
#include <malloc.h>

#include "app/cli/command_line.h"

int main(int argc, char** argv) {
  // llvmpipe allocates and frees large buffers every frame; keeping them off mmap halves the
  // frame time at 100k particles (shared/notes/osmesa-imgui-ffmpeg.md).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  return droplab::Main(argc, argv);
}
