// The librealsense2 D455 backend. Compiled only when CMake finds realsense2 (see CMakeLists.txt);
// written against librealsense2's C++ API (rs.hpp), compile-checked as README.md describes.
#include "kestrel/capture/realsense_backend.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <librealsense2/rs.hpp>

#include "kestrel/capture/depth_units.hpp"
#include "kestrel/capture/frame_clock.hpp"
#include "kestrel/capture/stream_health.hpp"

namespace kestrel::capture {
namespace {

constexpr unsigned kPollMs = 100;        // try_wait_for_frames slice: how often stop() and a lost device are seen
constexpr int kStallsBeforeHardwareReset = 2;  // consecutive stalls (device present, no frames) -> hardware reset

int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string info(const rs2::device& dev, rs2_camera_info what) {
  return dev.supports(what) ? std::string(dev.get_info(what)) : std::string();
}

DeviceTimeDomain domain_of(rs2_timestamp_domain d) {
  switch (d) {
    case RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME: return DeviceTimeDomain::kGlobal;
    case RS2_TIMESTAMP_DOMAIN_HARDWARE_CLOCK: return DeviceTimeDomain::kHardware;
    default: return DeviceTimeDomain::kSystem;
  }
}

// rs2_intrinsics -> what sensor_msgs/CameraInfo carries. The D455's depth stream is rectified
// (Brown-Conrady with zero coefficients), which ROS calls plumb_bob.
CameraModel camera_model(const rs2_intrinsics& in) {
  CameraModel m;
  m.pinhole.width = in.width;
  m.pinhole.height = in.height;
  m.pinhole.fx = in.fx;
  m.pinhole.fy = in.fy;
  m.pinhole.cx = in.ppx;
  m.pinhole.cy = in.ppy;
  switch (in.model) {
    case RS2_DISTORTION_NONE:
    case RS2_DISTORTION_BROWN_CONRADY:
      m.distortion_model = "plumb_bob";
      break;
    case RS2_DISTORTION_INVERSE_BROWN_CONRADY:
      m.distortion_model = "inverse_brown_conrady";
      break;
    case RS2_DISTORTION_MODIFIED_BROWN_CONRADY:
      m.distortion_model = "modified_brown_conrady";
      break;
    case RS2_DISTORTION_KANNALA_BRANDT4:
      m.distortion_model = "equidistant";
      break;
    default:
      m.distortion_model = "unknown";
      break;
  }
  for (int i = 0; i < 5; ++i) m.distortion[i] = in.model == RS2_DISTORTION_NONE ? 0.0 : in.coeffs[i];
  return m;
}

class RealSenseBackend : public DepthBackend {
 public:
  explicit RealSenseBackend(RealSenseConfig config)
      : config_(std::move(config)), backoff_(config_.reconnect_initial_s, config_.reconnect_max_s) {}

  ~RealSenseBackend() override {
    try {
      ctx_.set_devices_changed_callback([](rs2::event_information&) {});
    } catch (const rs2::error&) {
    }
  }

  std::string describe() const override {
    std::string s = "RealSense " + (config_.serial.empty() ? std::string("(first D400 found)") : "serial " + config_.serial) +
                    ", Z16 " + std::to_string(config_.width) + "x" + std::to_string(config_.height) + " at " +
                    std::to_string(config_.fps) + " Hz, filters:";
    const std::vector<std::string> chain = filter_names();
    if (chain.empty()) s += " none";
    for (const auto& f : chain) s += " " + f;
    return s;
  }

  RunEnd run(CaptureSink& sink) override {
    ctx_.set_devices_changed_callback([this](rs2::event_information& ev) {
      std::lock_guard<std::mutex> lock(device_mutex_);
      if (active_ && ev.was_removed(*active_)) device_lost_ = true;
    });
    bool first_connection = true;
    int consecutive_stalls = 0;
    while (!stop_) {
      bool streamed = false;
      StreamEnd end = StreamEnd::kFailed;
      try {
        if (connect(sink)) {
          if (!first_connection) sink.on_event({"reconnects", "RealSense " + serial_ + " streams again", false});
          first_connection = false;
          end = stream(sink, &streamed);
        }
      } catch (const rs2::error& e) {
        sink.on_event({"device_errors", "RealSense " + (serial_.empty() ? config_.serial : serial_) + ": " + e.what() +
                                            (e.get_failed_function().empty() ? "" : " (in " + e.get_failed_function() + ")")});
      } catch (const std::exception& e) {
        sink.on_event({"device_errors", "RealSense " + serial_ + ": " + e.what()});
      }
      disconnect();
      if (stop_) break;
      if (streamed) backoff_.reset();
      consecutive_stalls = end == StreamEnd::kStalled ? consecutive_stalls + 1 : 0;
      if (consecutive_stalls >= kStallsBeforeHardwareReset) {
        hardware_reset(sink);
        consecutive_stalls = 0;
      }
      const double delay = backoff_.next_s();
      sink.on_event({"", "RealSense: next connection attempt in " + std::to_string(delay) + " s", false});
      if (!sleep_s(delay)) break;
    }
    disconnect();
    return RunEnd::kStopped;
  }

  void stop() override {
    stop_ = true;
    {
      std::lock_guard<std::mutex> lock(sleep_mutex_);
    }
    sleep_cv_.notify_all();
  }

 private:
  enum class StreamEnd { kStopped, kStalled, kLost, kFailed };

  std::vector<std::string> filter_names() const {
    std::vector<std::string> n;
    const bool disparity = config_.disparity.enabled && (config_.spatial.enabled || config_.temporal.enabled);
    if (config_.decimation.enabled) n.push_back("decimation");
    if (disparity) n.push_back("depth_to_disparity");
    if (config_.spatial.enabled) n.push_back("spatial");
    if (config_.temporal.enabled) n.push_back("temporal");
    if (disparity) n.push_back("disparity_to_depth");
    if (config_.hole_filling.enabled) n.push_back("hole_filling");
    return n;
  }

  // Intel's order: decimation -> depth-to-disparity -> spatial -> temporal -> disparity-to-depth -> hole filling.
  // Made anew for every connection: the temporal filter's history belongs to one stream.
  void build_filters(CaptureSink& sink) {
    chain_.clear();
    const bool disparity = config_.disparity.enabled && (config_.spatial.enabled || config_.temporal.enabled);
    if (config_.decimation.enabled) {
      rs2::decimation_filter f;
      set_filter_option(f, RS2_OPTION_FILTER_MAGNITUDE, config_.decimation.magnitude, "filters.decimation.magnitude", sink);
      chain_.push_back(f);
    }
    if (disparity) chain_.push_back(rs2::disparity_transform(true));
    if (config_.spatial.enabled) {
      rs2::spatial_filter f;
      set_filter_option(f, RS2_OPTION_FILTER_MAGNITUDE, config_.spatial.magnitude, "filters.spatial.magnitude", sink);
      set_filter_option(f, RS2_OPTION_FILTER_SMOOTH_ALPHA, config_.spatial.smooth_alpha, "filters.spatial.smooth_alpha", sink);
      set_filter_option(f, RS2_OPTION_FILTER_SMOOTH_DELTA, config_.spatial.smooth_delta, "filters.spatial.smooth_delta", sink);
      set_filter_option(f, RS2_OPTION_HOLES_FILL, config_.spatial.hole_fill, "filters.spatial.hole_fill", sink);
      chain_.push_back(f);
    }
    if (config_.temporal.enabled) {
      rs2::temporal_filter f;
      set_filter_option(f, RS2_OPTION_FILTER_SMOOTH_ALPHA, config_.temporal.smooth_alpha, "filters.temporal.smooth_alpha", sink);
      set_filter_option(f, RS2_OPTION_FILTER_SMOOTH_DELTA, config_.temporal.smooth_delta, "filters.temporal.smooth_delta", sink);
      // librealsense's temporal filter takes its persistence mode through RS2_OPTION_HOLES_FILL.
      set_filter_option(f, RS2_OPTION_HOLES_FILL, config_.temporal.persistence, "filters.temporal.persistence", sink);
      chain_.push_back(f);
    }
    if (disparity) chain_.push_back(rs2::disparity_transform(false));
    if (config_.hole_filling.enabled) {
      rs2::hole_filling_filter f;
      set_filter_option(f, RS2_OPTION_HOLES_FILL, config_.hole_filling.mode, "filters.hole_filling.mode", sink);
      chain_.push_back(f);
    }
  }

  // Sets an option if the device (or filter) has it and the value is in its range; else reports
  // the key and leaves the device's value.
  void set_checked(const rs2::options& o, rs2_option option, double value, const std::string& key, CaptureSink& sink) {
    const std::string name = rs2_option_to_string(option);
    if (!o.supports(option)) {
      sink.on_event({"options_unsupported", "RealSense " + serial_ + " has no option " + name + " (realsense." + key +
                                                "); left as it is"});
      return;
    }
    if (o.is_option_read_only(option)) {
      sink.on_event({"options_unsupported", "RealSense " + serial_ + ": option " + name + " is read-only now (realsense." +
                                                key + "); left as it is"});
      return;
    }
    const rs2::option_range range = o.get_option_range(option);
    if (value < range.min || value > range.max) {
      sink.on_event({"options_out_of_range", "RealSense " + serial_ + ": realsense." + key + " = " +
                                                 std::to_string(value) + " is outside " + name + "'s range [" +
                                                 std::to_string(range.min) + ", " + std::to_string(range.max) +
                                                 "]; left at " + std::to_string(o.get_option(option))});
      return;
    }
    o.set_option(option, static_cast<float>(value));
  }
  void set_filter_option(const rs2::filter& f, rs2_option option, double value, const std::string& key, CaptureSink& sink) {
    set_checked(f, option, value, key, sink);
  }

  void configure_sensor(rs2::depth_sensor& sensor, CaptureSink& sink) {
    set_checked(sensor, RS2_OPTION_GLOBAL_TIME_ENABLED, config_.global_time ? 1.0 : 0.0, "global_time", sink);
    const double emitter = config_.emitter == EmitterMode::kOff ? 0.0 : config_.emitter == EmitterMode::kLaser ? 1.0 : 2.0;
    set_checked(sensor, RS2_OPTION_EMITTER_ENABLED, emitter, "emitter.mode", sink);
    if (config_.emitter != EmitterMode::kOff) {
      set_checked(sensor, RS2_OPTION_LASER_POWER, config_.laser_power_mw, "emitter.laser_power_mw", sink);
    }
    set_checked(sensor, RS2_OPTION_ENABLE_AUTO_EXPOSURE, config_.auto_exposure ? 1.0 : 0.0, "exposure.auto", sink);
    if (!config_.auto_exposure) {
      set_checked(sensor, RS2_OPTION_EXPOSURE, config_.exposure_us, "exposure.exposure_us", sink);
      set_checked(sensor, RS2_OPTION_GAIN, config_.gain, "exposure.gain", sink);
    }
  }

  std::optional<rs2::device> find_device(CaptureSink& sink) {
    const rs2::device_list list = ctx_.query_devices();
    std::string seen;
    for (uint32_t i = 0; i < list.size(); ++i) {
      rs2::device dev = list[i];
      const std::string serial = info(dev, RS2_CAMERA_INFO_SERIAL_NUMBER);
      const std::string name = info(dev, RS2_CAMERA_INFO_NAME);
      const std::string line = info(dev, RS2_CAMERA_INFO_PRODUCT_LINE);
      seen += (seen.empty() ? "" : ", ") + serial + " (" + name + ")";
      if (config_.serial.empty() ? line == "D400" : serial == config_.serial) return dev;
    }
    const std::string wanted = config_.serial.empty() ? "no RealSense D400 camera" : "no RealSense camera with serial " + config_.serial;
    sink.on_event({"device_missing", wanted + " is connected (" + (seen.empty() ? "none found" : "found: " + seen) +
                                         "); check the USB 3 cable and the udev rules (components/capture/README.md)"});
    return std::nullopt;
  }

  std::string depth_modes(const rs2::depth_sensor& sensor) const {
    std::string modes;
    for (const rs2::stream_profile& p : sensor.get_stream_profiles()) {
      if (p.stream_type() != RS2_STREAM_DEPTH || p.format() != RS2_FORMAT_Z16) continue;
      if (auto v = p.as<rs2::video_stream_profile>()) {
        modes += (modes.empty() ? "" : ", ") + std::to_string(v.width()) + "x" + std::to_string(v.height()) + "@" +
                 std::to_string(v.fps());
      }
    }
    return modes;
  }

  bool connect(CaptureSink& sink) {
    std::optional<rs2::device> dev = find_device(sink);
    if (!dev) return false;
    serial_ = info(*dev, RS2_CAMERA_INFO_SERIAL_NUMBER);
    rs2::depth_sensor sensor = dev->first<rs2::depth_sensor>();

    rs2::config cfg;
    cfg.enable_device(serial_);
    cfg.enable_stream(RS2_STREAM_DEPTH, config_.width, config_.height, RS2_FORMAT_Z16, config_.fps);
    pipe_ = rs2::pipeline(ctx_);
    if (!cfg.can_resolve(pipe_)) {
      sink.on_event({"stream_unsupported", "RealSense " + serial_ + " cannot stream Z16 " + std::to_string(config_.width) +
                                               "x" + std::to_string(config_.height) + " at " + std::to_string(config_.fps) +
                                               " Hz (realsense.width/height/fps); its Z16 modes: " + depth_modes(sensor)});
      return false;
    }
    const std::string usb = info(*dev, RS2_CAMERA_INFO_USB_TYPE_DESCRIPTOR);
    if (!usb.empty() && usb[0] == '2') {
      sink.on_event({"usb2_connections", "RealSense " + serial_ + " is on USB " + usb +
                                             ": depth at 848x480 needs USB 3 (a USB 3 port and cable)"});
    }
    configure_sensor(sensor, sink);
    build_filters(sink);
    clock_.reset();
    gaps_.restart();
    {
      std::lock_guard<std::mutex> lock(device_mutex_);
      active_ = *dev;
      device_lost_ = false;
    }
    rs2::pipeline_profile profile = pipe_.start(cfg);
    streaming_ = true;
    const float scale = profile.get_device().first<rs2::depth_sensor>().get_depth_scale();
    sink.on_event({"", "RealSense " + info(*dev, RS2_CAMERA_INFO_NAME) + " " + serial_ + " (firmware " +
                           info(*dev, RS2_CAMERA_INFO_FIRMWARE_VERSION) + ", USB " + usb + ") streaming; depth scale " +
                           std::to_string(scale) + " m per unit",
                   false});
    return true;
  }

  StreamEnd stream(CaptureSink& sink, bool* streamed) {
    using Clock = std::chrono::steady_clock;
    Clock::time_point last_frame = Clock::now();
    bool warned_arrival_stamps = false;
    while (!stop_) {
      if (device_lost_) {
        sink.on_event({"disconnects", "RealSense " + serial_ + " was disconnected"});
        return StreamEnd::kLost;
      }
      rs2::frameset frames;
      if (!pipe_.try_wait_for_frames(&frames, kPollMs)) {
        const double silent_s = std::chrono::duration<double>(Clock::now() - last_frame).count();
        if (silent_s > config_.frame_timeout_s) {
          sink.on_event({"stalls", "RealSense " + serial_ + ": no frame for " + std::to_string(silent_s) +
                                       " s (realsense.frame_timeout_s " + std::to_string(config_.frame_timeout_s) + ")"});
          return StreamEnd::kStalled;
        }
        continue;
      }
      const int64_t arrival_ns = system_now_ns();
      last_frame = Clock::now();
      rs2::depth_frame depth = frames.get_depth_frame();
      if (!depth) continue;
      *streamed = true;

      const uint64_t lost = gaps_.observe(depth.get_frame_number());
      if (lost > 0) {
        sink.on_event({"frames_dropped_device", "RealSense " + serial_ + ": " + std::to_string(lost) +
                                                    " frames lost before frame " + std::to_string(depth.get_frame_number()),
                       true, lost});
      }
      std::optional<double> readout_after_exposure_us;
      if (depth.supports_frame_metadata(RS2_FRAME_METADATA_FRAME_TIMESTAMP) &&
          depth.supports_frame_metadata(RS2_FRAME_METADATA_SENSOR_TIMESTAMP)) {
        readout_after_exposure_us = static_cast<double>(depth.get_frame_metadata(RS2_FRAME_METADATA_FRAME_TIMESTAMP) -
                                                        depth.get_frame_metadata(RS2_FRAME_METADATA_SENSOR_TIMESTAMP));
      }
      const rs2_timestamp_domain domain = depth.get_frame_timestamp_domain();
      if (domain == RS2_TIMESTAMP_DOMAIN_SYSTEM_TIME && !warned_arrival_stamps) {
        warned_arrival_stamps = true;
        sink.on_event({"stamps_from_arrival", "RealSense " + serial_ +
                                                  ": no frame metadata, stamps are arrival times (late by the USB "
                                                  "transfer); install Intel's kernel patches or DKMS package"});
      }
      const int64_t stamp_ns = clock_.stamp_ns(domain_of(domain), depth.get_timestamp(), arrival_ns, readout_after_exposure_us);

      rs2::frame processed = depth;
      for (const rs2::filter& f : chain_) processed = f.process(processed);
      const rs2::depth_frame out = processed.as<rs2::depth_frame>();
      if (!out) {
        sink.on_event({"frames_skipped_filter", "RealSense " + serial_ + ": the filter chain returned no depth frame"});
        continue;
      }
      publish(out, stamp_ns, arrival_ns, sink);
    }
    return StreamEnd::kStopped;
  }

  void publish(const rs2::depth_frame& depth, int64_t stamp_ns, int64_t arrival_ns, CaptureSink& sink) {
    const rs2_intrinsics intrinsics = depth.get_profile().as<rs2::video_stream_profile>().get_intrinsics();
    const double metres_per_unit = depth.get_units();
    if (!units_ || units_metres_per_unit_ != metres_per_unit) {
      // D455: 0.001 m per unit -> 1000 units per metre, a copy. Another depth unit is converted.
      const double per_metre = std::abs(metres_per_unit - 0.001) < 1e-9 ? 1000.0 : 1.0 / metres_per_unit;
      units_ = std::make_unique<DepthUnitConverter>(per_metre);
      units_metres_per_unit_ = metres_per_unit;
    }
    const int w = depth.get_width(), h = depth.get_height();
    const int stride_px = depth.get_stride_in_bytes() / 2;
    frame_.sequence = sequence_++;
    frame_.stamp_ns = stamp_ns;
    frame_.captured_ns = arrival_ns;
    frame_.late_ns = 0;
    frame_.camera = camera_model(intrinsics);
    frame_.origin = serial_;
    frame_.depth_mm.resize(static_cast<std::size_t>(w) * h);
    const auto* raw = static_cast<const uint16_t*>(depth.get_data());
    std::size_t out_of_range = 0;
    for (int r = 0; r < h; ++r) {
      out_of_range += units_->convert(raw + static_cast<std::size_t>(r) * stride_px, w,
                                      frame_.depth_mm.data() + static_cast<std::size_t>(r) * w);
    }
    if (out_of_range > 0) {
      sink.on_event({"pixels_out_of_range", "RealSense " + serial_ + ": " + std::to_string(out_of_range) +
                                                " pixels beyond 65.535 m set to 0", true, out_of_range});
    }
    sink.on_frame(frame_);
  }

  void disconnect() {
    if (streaming_) {
      try {
        pipe_.stop();
      } catch (const rs2::error&) {
        // Stopping a pipeline whose device is gone throws; there is nothing left to stop.
      }
      streaming_ = false;
    }
    std::lock_guard<std::mutex> lock(device_mutex_);
    active_.reset();
  }

  void hardware_reset(CaptureSink& sink) {
    try {
      const rs2::device_list list = ctx_.query_devices();
      for (uint32_t i = 0; i < list.size(); ++i) {
        rs2::device dev = list[i];
        if (info(dev, RS2_CAMERA_INFO_SERIAL_NUMBER) == serial_) {
          sink.on_event({"hardware_resets", "RealSense " + serial_ + " stalled " + std::to_string(kStallsBeforeHardwareReset) +
                                                " times in a row: hardware reset"});
          dev.hardware_reset();
          return;
        }
      }
    } catch (const rs2::error& e) {
      sink.on_event({"device_errors", "RealSense " + serial_ + ": hardware reset failed: " + e.what()});
    }
  }

  bool sleep_s(double s) {
    std::unique_lock<std::mutex> lock(sleep_mutex_);
    sleep_cv_.wait_for(lock, std::chrono::duration<double>(s), [this] { return stop_.load(); });
    return !stop_;
  }

  RealSenseConfig config_;
  Backoff backoff_;
  rs2::context ctx_;
  rs2::pipeline pipe_{ctx_};
  bool streaming_ = false;
  std::vector<rs2::filter> chain_;
  std::string serial_;
  FrameClock clock_;
  FrameGapCounter gaps_;
  std::unique_ptr<DepthUnitConverter> units_;
  double units_metres_per_unit_ = 0.0;
  DepthFrame frame_;
  uint64_t sequence_ = 0;

  std::mutex device_mutex_;  // active_ is read by librealsense's devices-changed callback thread
  std::optional<rs2::device> active_;
  std::atomic<bool> device_lost_{false};

  std::atomic<bool> stop_{false};
  std::mutex sleep_mutex_;
  std::condition_variable sleep_cv_;
};

}  // namespace

bool realsense_backend_available() { return true; }

std::unique_ptr<DepthBackend> make_realsense_backend(const RealSenseConfig& config) {
  config.validate();
  return std::make_unique<RealSenseBackend>(config);
}

}  // namespace kestrel::capture
