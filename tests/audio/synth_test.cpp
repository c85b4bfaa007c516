// The synthesiser on its own: its pitch against the quarter-wave formula, loudness against the
// catch rate, silence without a stream, determinism; the WAV bytes, the path check, the ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "audio/audio.hpp"
#include "core/errors.hpp"
#include "spectrum.hpp"

namespace pourlab::audio {
namespace {

std::vector<float> render_one(double air_column, double radius, double rate, double seconds, std::uint64_t seed = 1) {
  Synth synth(SynthOptions{kSampleRate, seed, 30});
  FrameCues cues;
  cues.vessels.push_back({0, air_column, radius, rate});
  std::vector<float> out;
  // Frame by frame, as the game feeds it (60 frames a second).
  for (int frame = 0; frame < static_cast<int>(seconds * 60); ++frame) {
    synth.set_cues(cues);
    synth.render(kSampleRate / 60, out);
  }
  return out;
}

double rms(std::span<const float> x) {
  double s = 0;
  for (float v : x) s += double(v) * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

TEST(Resonance, IsTheQuarterWaveWithEndCorrection) {
  EXPECT_DOUBLE_EQ(resonance_hz(10, 3), 34300.0 / (4.0 * (10 + 0.61 * 3)));
  EXPECT_DOUBLE_EQ(resonance_hz(-1, 3), resonance_hz(0, 3));  // clamped: no negative column
  EXPECT_LT(resonance_hz(12, 4), resonance_hz(6, 4));         // a shorter column rings higher
  EXPECT_EQ(resonance_hz(0, 0), 20000.0);
}

// The unit test of the issue: the dominant frequency of the synthesised sound for fixed L and
// r against c / (4 (L + 0.61 r)), within 3 %, from a deep cup (600 Hz) to a nearly full one.
TEST(Synth, DominantFrequencyIsTheFormulasWithinThreePercent) {
  double worst = 0;
  for (const auto& [l, r] : std::vector<std::pair<double, double>>{{14, 3}, {10, 4}, {6, 3}, {3, 2.5}, {1, 3}, {0.3, 1.5}}) {
    const auto x = render_one(l, r, 20, 1.0);
    const std::span<const float> settled(x.data() + kSampleRate / 10, x.size() - kSampleRate / 10);
    const double want = resonance_hz(l, r);
    const double got = audio_test::dominant_hz(settled, kSampleRate, 100, 12000);
    EXPECT_NEAR(got, want, 0.03 * want) << "L " << l << " r " << r;
    worst = std::max(worst, std::abs(got / want - 1));
  }
  std::printf("worst pitch error %.2f %%\n", 100 * worst);  // docs/audio.md quotes it
}

TEST(Synth, SameCuesAndSeedSameSamplesAnotherSeedOthers) {
  EXPECT_EQ(render_one(8, 3, 15, 0.5, 7), render_one(8, 3, 15, 0.5, 7));
  EXPECT_NE(render_one(8, 3, 15, 0.5, 7), render_one(8, 3, 15, 0.5, 8));
}

TEST(Synth, SilentWithoutAStreamAndLouderWithAFasterOne) {
  const auto still = render_one(8, 3, 0, 0.5);
  EXPECT_EQ(rms(still), 0.0);
  const auto slow = render_one(8, 3, 2, 1.0), fast = render_one(8, 3, 18, 1.0);
  const std::span<const float> s(slow.data() + kSampleRate / 2, kSampleRate / 2), f(fast.data() + kSampleRate / 2, kSampleRate / 2);
  // Loudness goes as sqrt(rate) below the full rate: 9 times the rate, 3 times the RMS.
  EXPECT_NEAR(rms(f) / rms(s), 3.0, 0.6);
  for (float v : fast) ASSERT_LE(std::abs(v), 1.0f);
}

TEST(Synth, ASpillOnTheFloorSoundsWithNoVesselAndStopsWhenItDoes) {
  Synth synth;
  FrameCues spill;
  spill.spill_rate_cc_s = 15;
  std::vector<float> out;
  for (int i = 0; i < 30; ++i) {
    synth.set_cues(spill);
    synth.render(800, out);
  }
  EXPECT_GT(rms(std::span<const float>(out).subspan(12000)), 0.01);
  std::vector<float> after;
  for (int i = 0; i < 60; ++i) {
    synth.set_cues(FrameCues{});
    synth.render(800, after);
  }
  EXPECT_LT(rms(std::span<const float>(after).subspan(after.size() - 4800)), 1e-3);  // faded out
}

TEST(Wav, HeaderAndSamplesLittleEndian) {
  const std::vector<std::int16_t> s{0, 1, -1, 32767};
  const std::string w = encode_wav(s, 48000);
  ASSERT_EQ(w.size(), 44u + 8u);
  EXPECT_EQ(w.substr(0, 4), "RIFF");
  EXPECT_EQ(w.substr(8, 8), "WAVEfmt ");
  EXPECT_EQ(w.substr(36, 4), "data");
  EXPECT_EQ(static_cast<unsigned char>(w[24]) | (static_cast<unsigned char>(w[25]) << 8), 48000 & 0xffff);
  EXPECT_EQ(static_cast<unsigned char>(w[46]), 1u);  // sample 1 = 0x0001
  EXPECT_EQ(static_cast<unsigned char>(w[48]), 0xffu);
  EXPECT_EQ(to_pcm16(2.0f), 32767);
  EXPECT_EQ(to_pcm16(-2.0f), -32767);
  EXPECT_EQ(to_pcm16(0.5f), 16384);
}

TEST(Wav, APathThatCannotTakeAFileIsBadInput) {
  EXPECT_THROW(check_wav_path("/no/such/folder/x.wav", "--audio-out"), InputError);
  EXPECT_THROW(check_wav_path("/tmp", "--audio-out"), InputError);
  EXPECT_THROW(check_wav_path("", "--audio-out"), InputError);
  EXPECT_NO_THROW(check_wav_path("/tmp/pourlab-audio-test-new.wav", "--audio-out"));
  EXPECT_NO_THROW(check_wav_path("/dev/null", "--audio-out"));
  try {
    check_wav_path("/no/such/folder/x.wav", "--audio-out");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--audio-out '/no/such/folder/x.wav'"), std::string::npos) << e.what();
  }
}

TEST(SampleRing, DropsWhatDoesNotFitAndGivesSilenceWhenDry) {
  SampleRing ring(5);
  EXPECT_EQ(ring.capacity(), 8u);
  const std::vector<std::int16_t> ten{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_EQ(ring.push(ten), 8u);
  std::vector<std::int16_t> out(10, -1);
  EXPECT_EQ(ring.pop(out), 8u);
  EXPECT_EQ(out, (std::vector<std::int16_t>{1, 2, 3, 4, 5, 6, 7, 8, 0, 0}));
  EXPECT_EQ(ring.size(), 0u);
}

TEST(SampleRing, AProducerAndAConsumerThreadSeeEverySampleInOrder) {
  SampleRing ring(256);
  constexpr int kCount = 50000;
  std::thread producer([&] {
    std::int16_t next = 0;
    for (int sent = 0; sent < kCount;) {
      std::int16_t block[37];
      for (auto& b : block) b = static_cast<std::int16_t>(next + (&b - block));
      const std::size_t n = ring.push(std::span<const std::int16_t>(block, std::min<std::size_t>(37, kCount - sent)));
      next = static_cast<std::int16_t>(next + n);
      sent += static_cast<int>(n);
    }
  });
  std::int16_t expect = 0;
  int got = 0, wrong = 0;
  std::vector<std::int16_t> buf(64);
  while (got < kCount) {
    const std::size_t n = ring.pop(std::span<std::int16_t>(buf.data(), std::min<std::size_t>(64, ring.size())));
    for (std::size_t i = 0; i < n; ++i, ++got) wrong += buf[i] != expect++;
  }
  producer.join();
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace pourlab::audio
