// The single-producer / single-consumer ring (audio.hpp). head_ counts samples pushed, tail_
// samples popped (both only grow; size_t wraps consistently). Each side writes only its own
// counter: the producer publishes its samples with a release store of head_, which the
// consumer's acquire load of head_ orders before its reads, and the other way round for the
// slots the consumer frees. No lock, no wait, no system call: the audio callback may run it.
#include "audio/audio.hpp"

namespace pourlab::audio {

namespace {
std::size_t power_of_two_at_least(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}
}  // namespace

SampleRing::SampleRing(std::size_t capacity)
    : buffer_(power_of_two_at_least(capacity < 2 ? 2 : capacity)), mask_(buffer_.size() - 1) {}

std::size_t SampleRing::push(std::span<const std::int16_t> samples) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  const std::size_t tail = tail_.load(std::memory_order_acquire);
  const std::size_t room = capacity() - (head - tail);
  const std::size_t n = samples.size() < room ? samples.size() : room;
  for (std::size_t i = 0; i < n; ++i) buffer_[(head + i) & mask_] = samples[i];
  head_.store(head + n, std::memory_order_release);
  return n;
}

std::size_t SampleRing::pop(std::span<std::int16_t> out) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  const std::size_t head = head_.load(std::memory_order_acquire);
  const std::size_t waiting = head - tail;
  const std::size_t n = out.size() < waiting ? out.size() : waiting;
  for (std::size_t i = 0; i < n; ++i) out[i] = buffer_[(tail + i) & mask_];
  for (std::size_t i = n; i < out.size(); ++i) out[i] = 0;
  tail_.store(tail + n, std::memory_order_release);
  return n;
}

std::size_t SampleRing::size() const {
  return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
}

}  // namespace pourlab::audio
