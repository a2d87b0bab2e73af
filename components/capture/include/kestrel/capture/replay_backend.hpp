// The replay backend (capture issue, item 2): depth from a folder in the TUM RGB-D layout
// (tum_dataset.hpp; also Bonn), from an MCAP recording (mcap_depth.hpp: `kestrel record`, a
// flight's flight.mcap) or from a folder in Kestrel's older layout (recording_format.hpp), at the recorded
// speed times rate_factor or one frame per step(), once or in a loop (replay_timeline.hpp), with
// the dataset's trajectory optionally handed on as odometry (groundtruth.hpp).
//
// A frame's PNG is decoded before its due time, so decoding does not delay it. A missing,
// corrupt, wrong-depth or wrong-size PNG is skipped and counted (frames_skipped_missing,
// frames_skipped_corrupt, frames_skipped_format) with one message naming the file; so are index
// lines that do not parse or go back in time (index_lines_*), reported at the start of run().
// Poses go out odometry_lead_s before their due time (a replay can give perception the pose
// bracket a live flight controller sends just after the frame).
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/depth_units.hpp"
#include "kestrel/capture/groundtruth.hpp"
#include "kestrel/capture/index_problem.hpp"
#include "kestrel/capture/mcap_depth.hpp"
#include "kestrel/capture/replay_timeline.hpp"

namespace kestrel::capture {

enum class ReplayFormat { kAuto, kTum, kKestrel, kMcap };
enum class ReplayPacing { kRecorded, kStepped };

struct ReplayConfig {
  std::string path;                       // the folder, or an .mcap file
  ReplayFormat format = ReplayFormat::kAuto;  // auto: an MCAP file -> mcap, depth.txt -> tum, kestrel_depth.yaml -> kestrel
  ReplayPacing pacing = ReplayPacing::kRecorded;
  double rate_factor = 1.0;               // (0, 100]: 2 plays twice as fast
  bool loop = false;
  StampMode stamps = StampMode::kRecorded;
  double tum_depth_units_per_metre = 5000.0;  // TUM, Bonn
  // TUM folders carry no intrinsics (width/height must match the PNGs): TUM's "ROS default" set
  // for its pre-registered depth, 640 x 480 px, fx = fy = 525, cx = 319.5, cy = 239.5 px.
  CameraModel tum_camera{PinholeCamera{640, 480, 525.0, 525.0, 319.5, 239.5}};
  bool publish_odometry = false;          // groundtruth.txt (tum) / odometry.csv (kestrel) / vehicle/odometry (mcap)
  double odometry_lead_s = 0.1;           // [0, 1] s
  GroundtruthConfig groundtruth;          // tum only

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// A folder that cannot be replayed at all (missing, no index, no usable frame): one line naming it.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the replay waits; tests give it a clock they drive.
class ReplayWaiter {
 public:
  virtual ~ReplayWaiter() = default;
  virtual int64_t elapsed_ns() = 0;       // monotonic, since the waiter was made
  virtual int64_t system_now_ns() = 0;    // system clock (stamps)
  // Returns at elapsed_ns() >= t (true) or when interrupted (false; stays interrupted).
  virtual bool wait_until(int64_t t_ns) = 0;
  virtual void interrupt() = 0;           // any thread
};
std::unique_ptr<ReplayWaiter> make_steady_waiter();

class ReplayBackend : public DepthBackend {
 public:
  // Reads the folder's indexes; throws ReplayError for a folder that cannot be replayed and
  // std::invalid_argument for a bad config. waiter: nullptr -> the steady clock.
  explicit ReplayBackend(ReplayConfig config, std::unique_ptr<ReplayWaiter> waiter = nullptr);
  ~ReplayBackend() override;

  std::string describe() const override;
  RunEnd run(CaptureSink& sink) override;
  void stop() override;
  bool step(int frames) override;

  ReplayFormat format() const { return format_; }
  std::size_t frame_count() const { return frames_.size(); }
  std::size_t pose_count() const { return poses_.size(); }
  const ReplayTimeline& timeline() const { return *timeline_; }
  // Stepped pacing: true while run() waits for a step (tests use it to know where it is).
  bool waiting_for_step() const { return waiting_for_step_; }

 private:
  struct Entry {
    int64_t recorded_ns;
    std::string file;   // relative to the root
    std::string where;  // index file and line (mcap: file, chunk and record offset)
    CameraModel camera;
    std::size_t mcap_frame = 0;  // mcap: the source's frame
  };
  struct Item {
    bool is_pose;
    std::size_t index;
    int64_t order_ns;  // due offset in pass 0, poses moved earlier by the lead
  };
  void load_tum();
  void load_kestrel();
  void load_mcap();
  void build_schedule();
  bool load_frame(const Entry& e, DepthFrame* frame, CaptureSink& sink);
  bool wait_for_step();

  ReplayConfig config_;
  ReplayFormat format_ = ReplayFormat::kAuto;
  std::unique_ptr<ReplayWaiter> waiter_;
  std::unique_ptr<DepthUnitConverter> units_;
  std::unique_ptr<McapDepthSource> mcap_;
  std::vector<Entry> frames_;
  std::vector<PoseSample> poses_;  // recorded stamps
  std::vector<IndexProblem> problems_;
  std::vector<Item> schedule_;
  std::unique_ptr<ReplayTimeline> timeline_;
  std::string source_;

  std::atomic<bool> stop_{false};
  std::mutex step_mutex_;
  std::condition_variable step_cv_;
  int64_t step_credits_ = 0;
  std::atomic<bool> waiting_for_step_{false};
};

}  // namespace kestrel::capture
