// Rendering cost of one simulated camera frame: with the pose's background cached (the common
// case in a learning run, which revisits the paper's 11x11 grid of poses), against a plain copy of
// the frame (the floor), and with a cache miss (the first visit of a pose).
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "sim/scenario_file.hpp"
#include "sim/scene_renderer.hpp"

namespace {

naoxcs::sim::CameraConfig Camera(const benchmark::State& state) {
  naoxcs::sim::CameraConfig config;
  config.width = static_cast<int>(state.range(0));
  config.height = static_cast<int>(state.range(1));
  return config;
}

void SizeArgs(benchmark::internal::Benchmark* b) {
  b->Args({320, 240})->Args({640, 480});
}

void RenderCached(benchmark::State& state, const char* scenario) {
  const naoxcs::sim::World world(naoxcs::sim::LoadScenario(scenario));
  naoxcs::sim::SceneRenderer renderer(Camera(state), 1);
  const naoxcs::msg::HeadPose pose{0.1, -0.2};
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(state.range(0) * state.range(1) * 3));
  renderer.RenderInto(world, pose, 0, frame.data(), static_cast<std::size_t>(state.range(0) * 3));
  std::int64_t t = 0;
  for (auto _ : state) {
    renderer.RenderInto(world, pose, t += 100'000'000, frame.data(),
                        static_cast<std::size_t>(state.range(0) * 3));
    benchmark::DoNotOptimize(frame.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.size()));
}
// One red ball (the paper's tasks) and five objects (the distractors scenario).
void BM_RenderCachedTwoLeft(benchmark::State& state) {
  RenderCached(state, "two-left");
}
void BM_RenderCachedDistractors(benchmark::State& state) {
  RenderCached(state, "distractors");
}
BENCHMARK(BM_RenderCachedTwoLeft)->Apply(SizeArgs);
BENCHMARK(BM_RenderCachedDistractors)->Apply(SizeArgs);

void BM_FrameCopy(benchmark::State& state) {
  std::vector<std::uint8_t> a(static_cast<std::size_t>(state.range(0) * state.range(1) * 3), 7);
  std::vector<std::uint8_t> b(a.size());
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * a.size()));
}
BENCHMARK(BM_FrameCopy)->Apply(SizeArgs);

void BM_RenderUncached(benchmark::State& state) {
  const naoxcs::sim::World world(naoxcs::sim::LoadScenario("distractors"));
  // A cache too small to hold anything: every frame recomputes its background.
  naoxcs::sim::SceneRenderer renderer(Camera(state), 1, 1);
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(state.range(0) * state.range(1) * 3));
  double yaw = 0.0;
  for (auto _ : state) {
    yaw += 0.001;
    renderer.RenderInto(world, {yaw, 0.0}, 0, frame.data(),
                        static_cast<std::size_t>(state.range(0) * 3));
    benchmark::DoNotOptimize(frame.data());
  }
}
BENCHMARK(BM_RenderUncached)->Apply(SizeArgs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
