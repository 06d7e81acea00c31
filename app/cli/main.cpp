// droplab: the command line (app/cli/command_line.h; every command in README.md).
#include <malloc.h>

#include "app/cli/command_line.h"

int main(int argc, char** argv) {
  // llvmpipe allocates and frees large buffers every frame: kept off mmap, they are reused
  // instead of mapped and zeroed anew each frame.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  return droplab::Main(argc, argv);
}
