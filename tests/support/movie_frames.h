#pragma once
// How many frames an MP4 decodes to: -1 when it cannot be opened. A movie that a stopped
// recording left is playable when this counts the frames it was given.
#include <string>

namespace droplab::test {

int DecodedFrames(const std::string& path);

}  // namespace droplab::test
