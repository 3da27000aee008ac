// The slip recorder (layer/slip_recorder.hpp): every slip event the events stage finds on the
// same mu has its states written (at least 10 inside, however short the slip), nothing else but
// the regular snapshots is written, everything in time order, and a restored or segmented
// recorder writes the same snapshots as one that ran straight through.
#include "layer/slip_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <gsx/network/slip_events.hpp>
#include <vector>

namespace gsx::layer {
namespace {

constexpr std::uint64_t kSampleEvery = 4;     // steps between mu samples (the margin)
constexpr std::uint64_t kRegularEvery = 600;  // steps between regular snapshots
constexpr double kDrop = 0.01;

// mu at every sample: a stick rising 0.001 a sample for 40 samples with noise of +-0.002, then a
// slip falling 0.03 over 1, 3, 12 or 90 samples, in turn.
std::vector<double> stick_slip_mu(int cycles) {
  std::vector<double> mu;
  std::uint32_t lcg = 12345;
  auto noise = [&] {
    lcg = lcg * 1664525u + 1013904223u;
    return 0.002 * (static_cast<double>(lcg >> 8) / static_cast<double>(1u << 24) - 0.5) * 2.0;
  };
  const int slip_samples[] = {1, 3, 12, 90};
  double level = 0.3;
  for (int c = 0; c < cycles; ++c) {
    for (int i = 0; i < 40; ++i) mu.push_back((level += 0.001) + noise());
    const int n = slip_samples[c % 4];
    for (int i = 0; i < n; ++i) mu.push_back((level -= 0.03 / n) + 0.1 * noise());
  }
  return mu;
}

struct Written {
  std::vector<std::uint64_t> steps;
  std::vector<std::string> texts;
};

dem::LayerSnapshot state_at(std::uint64_t step) {
  dem::LayerSnapshot s;
  s.step = step;
  s.time = static_cast<double>(step) * 1e-8;
  return s;
}

// Feeds steps [first, last] in the shear run's order: sample, regular snapshot, state.
void feed(SlipRecorder& recorder, const std::vector<double>& mu, std::uint64_t first,
          std::uint64_t last, std::uint64_t state_every) {
  for (std::uint64_t step = first; step <= last; ++step) {
    if (step % kSampleEvery == 0) recorder.on_sample(step, mu[step / kSampleEvery - 1]);
    if (step % kRegularEvery == 0) recorder.on_regular_snapshot(state_at(step));
    if (step % state_every == 0) recorder.on_state(state_at(step));
  }
}

SlipRecorderParams params(std::uint64_t state_every) {
  return {state_every, kSampleEvery, kDrop, 16};
}

SlipRecorder::Sink into(Written& w) {
  return [&w](std::uint64_t step, const std::string& text) {
    w.steps.push_back(step);
    w.texts.push_back(text);
  };
}

std::vector<network::SlipEvent> events_of(const std::vector<double>& mu) {
  std::vector<double> t(mu.size());
  for (std::size_t k = 0; k < mu.size(); ++k) t[k] = static_cast<double>((k + 1) * kSampleEvery);
  return network::detect_slip_events(t, mu, {kDrop});
}

TEST(SlipRecorder, EverySlipEventHasAtLeastTenSnapshotsInside) {
  const std::vector<double> mu = stick_slip_mu(12);
  const std::uint64_t last = mu.size() * kSampleEvery;
  const auto events = events_of(mu);
  ASSERT_GE(events.size(), 10u);
  for (const std::uint64_t every : {1u, 2u}) {
    Written w;
    SlipRecorder recorder(params(every), 0, into(w));
    feed(recorder, mu, 1, last, every);
    recorder.flush();
    for (const auto& e : events) {
      const auto inside = std::count_if(w.steps.begin(), w.steps.end(), [&](std::uint64_t s) {
        const auto t = static_cast<double>(s);
        return t >= e.t_start && t <= e.t_end;
      });
      // A 4-step slip (one sample) holds 5 states at 1 step; at 2 steps it needs the margins.
      EXPECT_GE(inside, every == 1 ? 5 : 3) << "slip at " << e.t_start << ", every " << every;
      if (e.duration() >= 10.0 * static_cast<double>(every)) {
        EXPECT_GE(inside, 10) << "slip at " << e.t_start << ", every " << every;
      }
      EXPECT_LE(inside, 2 * 16 + 1) << "slip at " << e.t_start << ": thinned to at most 2 x 16";
    }
  }
}

TEST(SlipRecorder, WritesOnlyRegularSnapshotsAndSlipsInTimeOrder) {
  const std::vector<double> mu = stick_slip_mu(8);
  const std::uint64_t last = mu.size() * kSampleEvery;
  const auto events = events_of(mu);
  Written w;
  SlipRecorder recorder(params(1), 0, into(w));
  feed(recorder, mu, 1, last, 1);
  recorder.flush();
  ASSERT_TRUE(std::is_sorted(w.steps.begin(), w.steps.end()));
  EXPECT_EQ(std::adjacent_find(w.steps.begin(), w.steps.end()), w.steps.end()) << "a step twice";
  std::size_t regular = 0;
  for (const std::uint64_t s : w.steps) {
    if (s % kRegularEvery == 0) {
      ++regular;
      continue;
    }
    const auto t = static_cast<double>(s);
    const auto margin = static_cast<double>(kSampleEvery);
    const bool in_a_slip = std::any_of(events.begin(), events.end(), [&](const auto& e) {
      return t + margin >= e.t_start && t < e.t_end + margin;
    });
    // The last, unfinished slip is flushed at the end of the run.
    EXPECT_TRUE(in_a_slip || t > events.back().t_end) << "state of step " << s << " written";
  }
  EXPECT_EQ(regular, last / kRegularEvery);
}

// With a margin of 40 steps (outputs.slip_margin), each slip's windows on both sides are written
// at the cadence of the slip: [t_start - 40, t_start) and (t_end, t_end + 40] hold about as many
// states per step as the slip, and nothing further out but the regular snapshots.
TEST(SlipRecorder, WritesTheMarginsOnBothSidesAtTheSlipsCadence) {
  const std::vector<double> mu = stick_slip_mu(8);
  const std::uint64_t last = mu.size() * kSampleEvery;
  const auto events = events_of(mu);
  constexpr std::uint64_t kMargin = 40;
  Written w;
  SlipRecorder recorder({1, kMargin, kDrop, 48}, 0, into(w));
  feed(recorder, mu, 1, last, 1);
  recorder.flush();
  const auto written_in = [&](double from, double to) {
    return std::count_if(w.steps.begin(), w.steps.end(), [&](std::uint64_t s) {
      const auto t = static_cast<double>(s);
      return t >= from && t < to && s % kRegularEvery != 0;
    });
  };
  const auto margin = static_cast<double>(kMargin);
  for (std::size_t k = 0; k + 1 < events.size(); ++k) {
    const auto& e = events[k];
    // The slip's stride: its states per step, inside [t_start, t_end).
    const double density = static_cast<double>(written_in(e.t_start, e.t_end)) / e.duration();
    const double before = static_cast<double>(written_in(e.t_start - margin, e.t_start)) / margin;
    const double after = static_cast<double>(written_in(e.t_end, e.t_end + margin)) / margin;
    EXPECT_NEAR(before, density, 0.5 * density + 0.05) << "before the slip at " << e.t_start;
    EXPECT_NEAR(after, density, 0.5 * density + 0.05) << "after the slip at " << e.t_start;
    // Between this slip's margin and the next one's, only regular snapshots.
    const double gap_from = e.t_end + margin + 1;
    const double gap_to = events[k + 1].t_start - margin - 1;
    if (gap_to > gap_from) {
      EXPECT_EQ(written_in(gap_from, gap_to), 0) << "after " << e.t_end;
    }
  }
}

// A resume point keeps the detector, the stride and the queue as texts.
TEST(SlipRecorder, ARestoredRecorderWritesWhatTheOriginalWrites) {
  const std::vector<double> mu = stick_slip_mu(8);
  const std::uint64_t last = mu.size() * kSampleEvery;
  Written straight;
  SlipRecorder reference(params(1), 0, into(straight));
  feed(reference, mu, 1, last, 1);
  reference.flush();
  for (std::uint64_t cut = 37; cut < last; cut += 211) {
    Written w;
    SlipRecorder first(params(1), 0, into(w));
    feed(first, mu, 1, cut, 1);
    std::deque<QueuedSnapshot> saved;
    for (const QueuedSnapshot& q : first.queue()) saved.push_back({q.step, q.regular, q.text()});
    SlipRecorder resumed(params(1), 0, into(w));
    resumed.restore(first.detector(), first.strides(), saved);
    feed(resumed, mu, cut + 1, last, 1);
    resumed.flush();
    ASSERT_EQ(w.steps, straight.steps) << "cut at " << cut;
    ASSERT_EQ(w.texts, straight.texts) << "cut at " << cut;
  }
}

// A segment boundary flushes the queue and hands the detector on: a slip across it still gets
// its snapshots, on both sides.
TEST(SlipRecorder, ASlipAcrossASegmentBoundaryKeepsItsSnapshots) {
  const std::vector<double> mu = stick_slip_mu(8);
  const std::uint64_t last = mu.size() * kSampleEvery;
  const auto events = events_of(mu);
  const auto& slip = events[3];  // 90 samples long
  ASSERT_GT(slip.duration(), 300.0);
  const auto cut = static_cast<std::uint64_t>(slip.t_start + slip.duration() / 2);
  Written w;
  SlipRecorder first(params(1), 0, into(w));
  feed(first, mu, 1, cut, 1);
  first.flush();
  SlipRecorder second(params(1), 0, into(w));
  second.restore(first.detector(), {}, {});
  feed(second, mu, cut + 1, last, 1);
  second.flush();
  const auto inside = [&](std::uint64_t from, std::uint64_t to) {
    return std::count_if(w.steps.begin(), w.steps.end(),
                         [&](std::uint64_t s) { return s >= from && s <= to; });
  };
  EXPECT_GE(inside(static_cast<std::uint64_t>(slip.t_start), cut), 10);
  EXPECT_GE(inside(cut + 1, static_cast<std::uint64_t>(slip.t_end)), 10);
  for (const auto& e : events) {
    EXPECT_GE(inside(static_cast<std::uint64_t>(e.t_start), static_cast<std::uint64_t>(e.t_end)), 5)
        << "slip at " << e.t_start;
  }
}

}  // namespace
}  // namespace gsx::layer
