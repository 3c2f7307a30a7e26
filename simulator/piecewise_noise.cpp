#include "simulator/piecewise_noise.hpp"

#include <memory>
#include <stdexcept>

namespace gnomon::events {
namespace {

TimeEvent sample_event(RunLoop* loop, std::shared_ptr<const PiecewiseNoise> noise,
                       std::uint64_t k) {
  TimeEvent e;
  e.name = noise->name;
  // Multiplied, never accumulated: sample k is at t0 + k * interval to the last bit.
  e.t = noise->t0 + static_cast<double>(k) * noise->interval_s;
  e.apply = [loop, noise, k](EventContext& ctx) {
    noise->sample(k, ctx.y.subspan(noise->offset, noise->count));
    loop->schedule_time_event(sample_event(loop, noise, k + 1));
  };
  return e;
}

}  // namespace

void add_piecewise_noise(RunLoop& loop, PiecewiseNoise noise) {
  if (!(noise.interval_s > 0.0)) throw std::invalid_argument(noise.name + ": interval must be > 0");
  auto shared = std::make_shared<const PiecewiseNoise>(std::move(noise));
  loop.add_time_event(sample_event(&loop, shared, 1));
}

}  // namespace gnomon::events
