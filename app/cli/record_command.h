#pragma once
// `droplab record CASE [--set KEY=VALUE]... [--mode MODE] [--overlay LIST] [--png DIR]
//  [--mp4 FILE] [--fps N] [--frame-dt SECONDS] [--size WxH] [--zoom X0,Y0,X1,Y1] [--threads N]`
// The engine steps in its own thread and hands a snapshot at every exact frame time
// (k * frame-dt) to this thread, which renders it and encodes it.
namespace droplab {

// Exit codes as for run: 0 done, 1 bad input (refused before the simulation starts),
// 3 blew up, 130 interrupted; the movie is closed and playable in every case but 1.
int RecordCommand(int argc, char** argv);

}  // namespace droplab
