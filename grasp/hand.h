// The paper's sensing hardware and Kamakura's grasp taxonomy as the glove
// simulator sees them: the 16 joint angles of an 18-sensor CyberGlove, the
// 16 capacitive pressure sensors, and for each of the 14 grasps a hand
// posture and a contact pattern.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace ghtk::grasp {

constexpr int kAngles = 16;   // radians
constexpr int kTactile = 16;  // psi, 0..kMaxPressure
constexpr int kChannels = kAngles + kTactile;
constexpr double kMaxPressure = 60.0;

using Posture = std::array<double, kAngles>;

// Column names of a capture, in CSV column order: the 16 angles, then the
// 16 tactile sensors (see recipes/grasp/README.md for the layout).
const std::array<const char*, kChannels>& channel_names();

// Angle indices.
enum Joint {
  kThumbRot, kThumbMcp, kThumbIp,   // 3 thumb flexions (TMC rotation, MCP, IP)
  kIndexMcp, kIndexPip,             // 2 flexions per finger
  kMiddleMcp, kMiddlePip,
  kRingMcp, kRingPip,
  kLittleMcp, kLittlePip,
  kAbdThumbIndex, kAbdIndexMiddle, kAbdMiddleRing, kAbdRingLittle,  // 4 abductions
  kPalmArch,
};

// Tactile indices (0-based within the tactile block).
enum Sensor {
  kPalmDistalRadial, kPalmDistalUlnar, kPalmProximalRadial, kPalmProximalUlnar,
  kTipThumb, kTipIndex, kTipMiddle, kTipRing, kTipLittle,
  kIndexRadialProximal, kIndexRadialMiddle, kIndexRadialDistal,
  kMiddleRadialMiddle, kMiddleRadialDistal,
  kThumbDistalUlnar, kThumbDistalRadial,
};

// One sensor of a contact pattern: nominal pressure while holding, and the
// probability that this contact is made in a given demonstration (secondary
// contacts depend on the object and on how it is held).
struct Contact {
  Sensor sensor;
  double psi;
  double reliability;
};

struct GraspClass {
  std::string name;   // Kamakura's abbreviation: PoS, PoH, ...
  std::string title;  // "power grip - standard type", ...
  Posture posture;
  std::vector<Contact> contacts;
};

// The 14 grasps, in the HMM list order of the task (PoS PoH PoI PoE PoD Lat
// Tpd TVI TVII PMF CMF Tip PE Add).
const std::vector<GraspClass>& grasp_classes();
// The relaxed open hand of the silences.
const Posture& rest_posture();

}  // namespace ghtk::grasp
