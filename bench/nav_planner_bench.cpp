// Issue 17's planning budget: A* on a 4000 x 4000 office map (5 cm cells, 200 m square) must take under 50 ms,
// median. Google Benchmark reports mean / median / stddev over repetitions:
//   build/bench/nav_planner_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "bench/office_grid.h"
#include "core/nav/cost_map.h"
#include "core/nav/global_planner.h"

namespace {

constexpr int kSide_cells = 4000;
constexpr double kResolution_m = 0.05;

const slamr::GridSnapshot& officeGrid() {
  static const slamr::GridSnapshot grid = slamr::bench::makeOfficeGrid(kSide_cells, kResolution_m);
  return grid;
}

const slamr::nav::CostMap& officeCostMap() {
  static const slamr::nav::CostMap map = [] {
    auto built = slamr::nav::CostMap::build(officeGrid(), {});
    if (!built) {
      std::fprintf(stderr, "%s\n", built.error().message.c_str());
      std::exit(1);
    }
    return std::move(*built);
  }();
  return map;
}

// Corridor cells (the lattice starts at 2.5 % of the side, corridors 2.4 m wide every 20 m).
double corridor_m(int block) { return kSide_cells / 40 * kResolution_m + 1.2 + 20.0 * block; }

void planBetween(benchmark::State& state, double sx, double sy, double gx, double gy) {
  const slamr::nav::CostMap& map = officeCostMap();
  slamr::nav::GlobalPlanner planner;
  double length_m = 0.0;
  for (auto _ : state) {
    auto path = planner.plan(map, sx, sy, gx, gy);
    if (!path) {
      state.SkipWithError(std::string(slamr::nav::describe(path.error())).c_str());
      return;
    }
    length_m = path->length_m();
    benchmark::DoNotOptimize(length_m);
  }
  state.counters["path_m"] = length_m;
  state.counters["expanded"] = static_cast<double>(planner.expandedCells());
}

// Corner to corner along corridors: the longest plan the floor offers (about 2 x 180 m).
void BM_PlanAcrossTheFloor(benchmark::State& state) {
  planBetween(state, corridor_m(0), corridor_m(0), corridor_m(8), corridor_m(8));
}
BENCHMARK(BM_PlanAcrossTheFloor)->Unit(benchmark::kMillisecond);

// From inside one room into a room several blocks away: doors, desks and the room lattice.
void BM_PlanRoomToRoom(benchmark::State& state) {
  planBetween(state, corridor_m(1) + 3.5, corridor_m(1) + 4.0, corridor_m(6) + 11.5, corridor_m(4) + 13.0);
}
BENCHMARK(BM_PlanRoomToRoom)->Unit(benchmark::kMillisecond);

// The cost map is rebuilt when a new map snapshot arrives, not for each plan: measured apart.
void BM_BuildCostMap(benchmark::State& state) {
  const slamr::GridSnapshot& grid = officeGrid();
  for (auto _ : state) {
    auto map = slamr::nav::CostMap::build(grid, {});
    benchmark::DoNotOptimize(map);
  }
}
BENCHMARK(BM_BuildCostMap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
