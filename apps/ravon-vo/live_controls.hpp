#pragma once
// The live view's keys: space pauses and resumes, n steps one frame (and pauses), s saves a snapshot.
// While paused the output stage holds its frame, so a finite source waits and a live one drops frames at
// the queues, counted as drops.
namespace ravon::apps {

class LiveControls {
 public:
  static constexpr int kPause = ' ', kStep = 'n', kSnapshot = 's';

  // A key as cv::waitKey returns it (-1: none; modifier bits above the low byte are ignored).
  void on_key(int key);
  // Whether the next frame must wait; a pending step lets one through.
  bool hold();
  bool paused() const { return paused_; }
  // Whether a snapshot was asked for since the last call.
  bool take_snapshot();

 private:
  bool paused_ = false;
  int steps_ = 0;
  bool snapshot_ = false;
};

}  // namespace ravon::apps
