// How the velocity solvers use the cores (recon/solve_rows.h): every unit once, each on one
// thread but the last, errors rethrown; and the Gauss-Seidel sweep's shortcuts for the
// multigrid (no largest change; the first colour from zero) give the same floats as the full
// sweep.
#include "recon/solve_rows.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "core/error.h"
#include "recon/mass_flow_solver.h"

namespace wc {
namespace {

TEST(SolveUnits, EveryUnitOnceEachSerialButTheLast) {
  set_thread_count(2);
  constexpr int kUnits = 17;
  std::vector<std::atomic<int>> runs(kUnits);
  std::vector<int> serial(kUnits, -1);
  solve_units(kUnits, [&](int k) {
    ++runs[std::size_t(k)];
    serial[std::size_t(k)] = serial_rows() ? 1 : 0;
  });
  for (int k = 0; k < kUnits; ++k) {
    EXPECT_EQ(runs[std::size_t(k)].load(), 1) << k;
    EXPECT_EQ(serial[std::size_t(k)], k < kUnits - 1 ? 1 : 0) << k;
  }
  EXPECT_FALSE(serial_rows());  // the scope ends with the unit
  set_thread_count(0);
}

TEST(SolveUnits, AnErrorIsRethrownAndStopsNewUnits) {
  set_thread_count(2);
  // Each unit takes a millisecond, so the other thread cannot run through the rest while the
  // error is thrown; without the stop all 200 would start.
  std::atomic<int> started{0};
  EXPECT_THROW(solve_units(200,
                           [&](int k) {
                             ++started;
                             if (k == 3) throw Error("unit 3 failed");
                             std::this_thread::sleep_for(std::chrono::milliseconds(1));
                           }),
               Error);
  EXPECT_LT(started.load(), 50);
  set_thread_count(0);
}

TEST(SolverRows, ASerialScopeRunsTheWholeRangeOnThisThread) {
  const SerialRows serial;
  int calls = 0;
  const std::thread::id me = std::this_thread::get_id();
  solver_rows(0, 1000, [&](int y0, int y1) {
    ++calls;
    EXPECT_EQ(y0, 0);
    EXPECT_EQ(y1, 1000);
    EXPECT_EQ(std::this_thread::get_id(), me);
  });
  EXPECT_EQ(calls, 1);
}

bool same_bits(const Field& a, const Field& b) {
  return a.same_size(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(GaussSeidelSweep, ShortcutsGiveTheFullSweepsFloats) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> d(-0.4f, 0.4f);
  for (auto [w, h] : {std::pair{37, 23}, std::pair{8, 9}, std::pair{2, 3}})
    for (bool advection : {false, true}) {
      Field e0(w, h), e1(w, h), h0(w, h), h1(w, h);
      for (Field* f : {&e0, &e1, &h0, &h1})
        for (std::size_t i = 0; i < f->size(); ++i) f->data()[i] = d(rng);
      MassFlowParams p;
      p.brightness = !advection;
      p.advection = advection;
      const FlowSystem s = build_flow_system(e0, e1, h0, h1, p);
      FlowSystem sp = s;
      for (auto [a, b] : {std::pair{&s.p11, &sp.p11},
                          {&s.p12, &sp.p12},
                          {&s.p22, &sp.p22},
                          {&s.fu, &sp.fu},
                          {&s.fv, &sp.fv}})
        to_split(*a, *b);
      if (advection) to_split(s.a, sp.a), to_split(s.b, sp.b);
      for (bool reverse : {false, true}) {
        Field u0(w, h), v0(w, h), u1(w, h), v1(w, h);  // zero
        const float full = gauss_seidel_sweep(sp, u0, v0, sp.fu, sp.fv, reverse, FlowLayout::Split);
        const float none =
            gauss_seidel_sweep(sp, u1, v1, sp.fu, sp.fv, reverse, FlowLayout::Split, false, true);
        EXPECT_GT(full, 0.0f);
        EXPECT_EQ(none, 0.0f);
        EXPECT_TRUE(same_bits(u0, u1) && same_bits(v0, v1))
            << w << "x" << h << " advection " << advection << " reverse " << reverse;
        // A second sweep (not from zero) without its change: the same floats again.
        gauss_seidel_sweep(sp, u0, v0, sp.fu, sp.fv, !reverse, FlowLayout::Split);
        gauss_seidel_sweep(sp, u1, v1, sp.fu, sp.fv, !reverse, FlowLayout::Split, false);
        EXPECT_TRUE(same_bits(u0, u1) && same_bits(v0, v1));
      }
    }
}

}  // namespace
}  // namespace wc
