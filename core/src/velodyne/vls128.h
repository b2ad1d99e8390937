#pragma once
// The Velodyne VLS-128 (Alpha Prime) packet layout, decoded beside the 16/32-laser decoder (decoder.h) with
// the same frame rules (cut angle, filters, partial frames, point order, point fields). (Private to core.)
//
// Facts (VLS-128 user manual; Nebula's and Velodyne's ROS decoders agree):
//  * 1206-byte payload, 12 blocks of 100 bytes: a bank flag (ff ee, ff dd, ff cc, ff bb = lasers 0-31,
//    32-63, 64-95, 96-127), azimuth u16 in 0.01°, 32 × (distance u16 in 4 mm, reflectivity u8); timestamp
//    u32 at 1200, return mode at 1204 (0x37/0x38/0x39), product byte 0xa1 at 1205.
//  * 128 lasers fire in 16 groups of 8 (group = laser / 8), 2.665 µs apart, with one idle slot after the
//    eighth group; a firing sequence lasts 53.3 µs. Single return: a packet holds three sequences (blocks
//    4s..4s+3 are banks 1-4 of sequence s). Dual return: blocks 2b and 2b+1 are the last and strongest
//    return of bank b of one sequence; blocks 8-11 are not decoded.
//  * Laser table (calibration): azimuth correction subtracted from the firing azimuth, elevation; both in
//    radians as in Velodyne's calibration YAML. The default is Nebula's VLS128.yaml (vls128_calibration.cpp).
//  * Firing azimuth (Vls128Interpolation::Sequence, by firing time): sequence azimuth + step to the next
//    sequence × (firing time ÷ 53.3 µs); the last sequence of a packet (the only one in dual mode) reuses
//    the previous step. Steps above twice the step at 20 Hz are replaced by the nearest plausible one.
//  * Vls128Interpolation::Driver (the default, so our clouds agree with those the ROS tools wrote from the
//    same bags) reproduces Velodyne's ROS driver and Nebula instead: they take the step
//    to the next *block*, which is 0 between the four banks of one sequence, so only bank 4 of the first
//    two sequences of a packet is interpolated (with the step to the next sequence), and they round the
//    corrected azimuth to 0.01°. Their clouds differ from the default by up to 0.12° in azimuth (over
//    1 cm beyond ~5 m).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lidarbench/velodyne/decoder.h"

namespace lb::velodyne {

inline constexpr int kVls128Lasers = 128;
inline constexpr uint8_t kVls128ProductId = 0xA1;
inline constexpr double kVls128DistanceResolutionM = 0.004;
inline constexpr double kVls128GroupPeriodUs = 2.665;
inline constexpr double kVls128SequencePeriodUs = 53.3;

struct Vls128Laser {
  double azimuthCorrectionRad = 0;  // rot_correction
  double elevationRad = 0;          // vert_correction
  double distanceCorrectionM = 0;   // dist_correction (added to non-zero distances)
};
using Vls128Calibration = std::array<Vls128Laser, kVls128Lasers>;
const Vls128Calibration& vls128DefaultCalibration();
// A Velodyne calibration YAML (lasers: [{laser_id, rot_correction, vert_correction, dist_correction}…]).
// Throws lb::Error naming the file.
Vls128Calibration loadVls128Calibration(const std::string& path);

// Firing time of laser `laser` inside its sequence, µs.
double vls128FiringTimeUs(int laser);
// True for a payload with the VLS-128 product byte or bank flags.
bool looksLikeVls128(std::span<const uint8_t> payload);

enum class Vls128Interpolation : uint8_t { Sequence, Driver };

// Same contract as FrameAssembler (model fixed to the VLS-128; `firstBlock` counts blocks of the packet).
class Vls128Assembler {
 public:
  Vls128Assembler(DecoderOptions options, const Vls128Calibration& calibration, std::string streamName = {},
                  Vls128Interpolation interpolation = Vls128Interpolation::Driver);
  ~Vls128Assembler();
  Vls128Assembler(Vls128Assembler&&) noexcept;
  Vls128Assembler& operator=(Vls128Assembler&&) noexcept;

  void addPacket(std::span<const uint8_t> payload, double hostTime, std::vector<AssembledFrame>& completed);
  std::vector<AssembledFrame> finish();
  void resumeAt(int64_t packetSequence, int firstBlock, int64_t frameIndex);
  // After resumeAt: the packet before the resumed one, so that a dual-return packet (one sequence, its
  // step taken from the previous packet) decodes as it did in a full pass.
  void primeWith(std::span<const uint8_t> previousPayload);
  void reservePoints(size_t points);
  std::optional<ReturnMode> captureReturnMode() const;
  Counters counters() const;
  const std::vector<std::string>& warnings() const;
  void setWarningsEnabled(bool enabled);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace lb::velodyne
