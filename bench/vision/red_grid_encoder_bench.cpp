// Frame -> 9 bits at the paper's 320x240 and at 640x480, against a plain pass over the same bytes
// (the floor any encoder that looks at every pixel must pay). Frames are rendered by the
// simulator from the distractors scenario, so the red test sees realistic colours.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "client/vision/red_grid_encoder.hpp"
#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"

namespace {

naoxcs::msg::CameraFrame RenderedFrame(int width, int height) {
  naoxcs::sim::SimulatedRobotConfig config;
  config.camera.width = width;
  config.camera.height = height;
  naoxcs::sim::SimulatedRobot robot(config, naoxcs::sim::LoadScenario("distractors"));
  robot.Step(naoxcs::msg::Direction::kUp);
  return robot.Capture();
}

void SizeArgs(benchmark::internal::Benchmark* b) {
  b->Args({320, 240})->Args({640, 480});
}

void EncodeWith(benchmark::State& state, const naoxcs::vision::GridConfig& config) {
  const auto frame =
      RenderedFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const naoxcs::vision::RedGridEncoder encoder(config);
  for (auto _ : state) {
    auto observation = encoder.Encode(frame);
    benchmark::DoNotOptimize(observation);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.pixels.size()));
}

// The default config: the band wraps through 0, no mask (the learning loop's path).
void BM_Encode(benchmark::State& state) {
  EncodeWith(state, {});
}
BENCHMARK(BM_Encode)->Apply(SizeArgs);

// A calibrated band that does not wrap (the orange-red apple's 7..15).
void BM_EncodeBandAboveZero(benchmark::State& state) {
  naoxcs::vision::GridConfig config;
  config.red = {7, 15, 123, 115};
  EncodeWith(state, config);
}
BENCHMARK(BM_EncodeBandAboveZero)->Apply(SizeArgs);

// The cleanups of config/vision-photo.json: region purity 0.5 and an opening of radius 2.
void BM_EncodeWithCleanup(benchmark::State& state) {
  naoxcs::vision::GridConfig config;
  config.open_radius_px = 2;
  config.min_region_purity = 0.5;
  EncodeWith(state, config);
}
BENCHMARK(BM_EncodeWithCleanup)->Apply(SizeArgs);

// The baseline: read every byte once and sum them.
void BM_MemoryPass(benchmark::State& state) {
  const auto frame =
      RenderedFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (const std::uint8_t v : frame.pixels) sum += v;
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.pixels.size()));
}
BENCHMARK(BM_MemoryPass)->Apply(SizeArgs);

// What the obvious OpenCV pipeline costs: cvtColor to HSV, two inRange, OR, countNonZero per cell.
void BM_OpenCvHsvPipeline(benchmark::State& state) {
  const auto frame =
      RenderedFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const cv::Mat bgr(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_8UC3,
                    const_cast<std::uint8_t*>(frame.pixels.data()), frame.step_bytes);
  const naoxcs::vision::RedThresholds t;
  cv::Mat hsv, low, high;
  for (auto _ : state) {
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::inRange(hsv, cv::Scalar(0, t.saturation_min, t.value_min), cv::Scalar(t.hue_max, 255, 255),
                low);
    cv::inRange(hsv, cv::Scalar(t.hue_min, t.saturation_min, t.value_min),
                cv::Scalar(179, 255, 255), high);
    cv::bitwise_or(low, high, low);
    int counts[9];
    for (int i = 0; i < 9; ++i) {
      const int x0 = (i % 3) * bgr.cols / 3, x1 = (i % 3 + 1) * bgr.cols / 3;
      const int y0 = (i / 3) * bgr.rows / 3, y1 = (i / 3 + 1) * bgr.rows / 3;
      counts[i] = cv::countNonZero(low(cv::Rect(x0, y0, x1 - x0, y1 - y0)));
    }
    benchmark::DoNotOptimize(counts);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.pixels.size()));
}
BENCHMARK(BM_OpenCvHsvPipeline)->Apply(SizeArgs);

}  // namespace

BENCHMARK_MAIN();
