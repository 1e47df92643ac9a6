#include "grasp/hand.h"

namespace ghtk::grasp {

const std::array<const char*, kChannels>& channel_names() {
  static const std::array<const char*, kChannels> names = {
      "thumb_rot", "thumb_mcp", "thumb_ip", "index_mcp", "index_pip", "middle_mcp",
      "middle_pip", "ring_mcp", "ring_pip", "little_mcp", "little_pip", "abd_thumb_index",
      "abd_index_middle", "abd_middle_ring", "abd_ring_little", "palm_arch",
      "palm_distal_radial", "palm_distal_ulnar", "palm_proximal_radial",
      "palm_proximal_ulnar", "tip_thumb", "tip_index", "tip_middle", "tip_ring",
      "tip_little", "index_radial_proximal", "index_radial_middle", "index_radial_distal",
      "middle_radial_middle", "middle_radial_distal", "thumb_distal_ulnar",
      "thumb_distal_radial"};
  return names;
}

const Posture& rest_posture() {
  //                         thumb rot/mcp/ip    index     middle    ring      little
  static const Posture rest = {0.50, 0.25, 0.20, 0.35, 0.30, 0.38, 0.32, 0.40, 0.35, 0.40, 0.37,
                               //  abductions TI IM MR RL, palm arch
                               0.45, 0.15, 0.14, 0.18, 0.15};
  return rest;
}

// Postures follow the taxonomy's descriptions (power grips wrap the fingers
// round the object with an arched palm, precision grips flex the fingers
// mildly and oppose the thumb, ...). TVI, TVII and Add are close in shape on
// purpose: the paper finds they differ mostly in contact.
const std::vector<GraspClass>& grasp_classes() {
  static const std::vector<GraspClass> classes = {
      {"PoS", "power grip - standard type",
       {0.90, 0.60, 0.45, 0.85, 1.10, 0.90, 1.15, 0.95, 1.15, 1.00, 1.10, 0.20, 0.05, 0.05, 0.08, 0.50},
       {{kPalmDistalRadial, 25, 0.95}, {kPalmDistalUlnar, 25, 0.95},
        {kPalmProximalRadial, 22, 0.95}, {kPalmProximalUlnar, 22, 0.95},
        {kTipIndex, 15, 0.7}, {kTipMiddle, 15, 0.7}, {kTipRing, 12, 0.6},
        {kTipLittle, 10, 0.5}, {kTipThumb, 15, 0.7}, {kThumbDistalUlnar, 10, 0.5}}},
      {"PoH", "power grip - hook type",
       {0.25, -0.05, -0.10, 0.45, 1.30, 0.45, 1.30, 0.45, 1.15, 0.45, 1.10, 0.10, 0.02, 0.15, 0.15, 0.15},
       {{kPalmDistalRadial, 30, 0.95}, {kPalmDistalUlnar, 30, 0.95},
        {kIndexRadialMiddle, 6, 0.3}}},
      {"PoI", "power grip - index extension type",
       {0.85, 0.40, 0.45, 0.25, 0.25, 1.05, 1.15, 1.10, 1.20, 1.05, 1.15, 0.30, 0.15, 0.00, 0.05, 0.45},
       {{kPalmDistalRadial, 20, 0.9}, {kPalmDistalUlnar, 20, 0.9},
        {kPalmProximalRadial, 18, 0.9}, {kPalmProximalUlnar, 18, 0.9},
        {kTipIndex, 20, 0.9}, {kTipMiddle, 12, 0.7}, {kTipRing, 12, 0.7},
        {kTipLittle, 10, 0.6}, {kTipThumb, 12, 0.7}}},
      {"PoE", "power grip - extension type",
       {0.95, 0.30, 0.35, 0.80, 0.65, 0.75, 0.50, 0.70, 0.40, 0.55, 0.35, 0.75, 0.03, 0.20, 0.25, 0.25},
       {{kPalmDistalRadial, 20, 0.9}, {kPalmProximalRadial, 20, 0.9}, {kTipThumb, 20, 0.9},
        {kTipIndex, 12, 0.7}, {kTipMiddle, 12, 0.7}, {kTipRing, 8, 0.5}}},
      {"PoD", "power grip - distal type",
       {0.55, 0.40, 0.20, 0.40, 0.50, 0.85, 0.80, 0.95, 0.95, 1.10, 1.00, 0.30, 0.15, 0.05, 0.10, 0.30},
       {{kTipRing, 15, 0.8}, {kTipLittle, 15, 0.8}, {kTipMiddle, 10, 0.6},
        {kThumbDistalUlnar, 15, 0.8}, {kPalmDistalUlnar, 10, 0.5},
        {kMiddleRadialMiddle, 10, 0.5}}},
      {"Lat", "lateral grip",
       {0.35, 0.30, 0.30, -0.05, 0.75, 1.20, 0.95, 1.15, 0.90, 1.10, 1.00, 0.05, -0.02, 0.07, 0.20, 0.10},
       {{kIndexRadialMiddle, 30, 0.95}, {kIndexRadialDistal, 30, 0.95},
        {kIndexRadialProximal, 10, 0.5}, {kTipThumb, 30, 0.95}}},
      {"Tpd", "tripod grip",
       {0.90, 0.45, 0.40, 0.55, 0.85, 0.70, 0.90, 0.95, 1.20, 1.25, 1.20, 0.25, 0.05, 0.15, 0.05, 0.25},
       {{kTipThumb, 25, 0.95}, {kTipIndex, 25, 0.95}, {kMiddleRadialDistal, 20, 0.9},
        {kIndexRadialProximal, 8, 0.4}}},
      {"TVI", "tripod grip - variation I",
       {0.90, 0.35, 0.30, 0.35, 0.50, 0.70, 0.70, 0.95, 1.20, 1.05, 1.15, 0.35, 0.10, 0.10, 0.10, 0.30},
       {{kTipThumb, 25, 0.95}, {kTipIndex, 30, 0.95}, {kMiddleRadialDistal, 15, 0.8},
        {kTipMiddle, 10, 0.5}}},
      {"TVII", "tripod grip - variation II",
       {0.82, 0.30, 0.40, 0.40, 0.55, 0.80, 0.75, 0.90, 1.05, 1.00, 1.10, 0.30, 0.10, 0.20, 0.10, 0.30},
       {{kIndexRadialDistal, 20, 0.9}, {kMiddleRadialMiddle, 15, 0.8},
        {kMiddleRadialDistal, 20, 0.9}, {kThumbDistalUlnar, 20, 0.9}}},
      {"PMF", "parallel mild flexion grip",
       {0.90, 0.30, 0.20, 0.70, 0.50, 0.70, 0.45, 0.70, 0.45, 0.70, 0.45, 0.60, 0.05, 0.05, 0.05, 0.25},
       {{kTipThumb, 20, 0.9}, {kTipIndex, 15, 0.85}, {kTipMiddle, 15, 0.85},
        {kTipRing, 15, 0.8}, {kTipLittle, 12, 0.7}}},
      {"CMF", "circular mild flexion grip",
       {0.90, 0.30, 0.40, 0.50, 0.70, 0.50, 0.60, 0.60, 0.60, 0.65, 0.60, 0.70, 0.35, 0.40, 0.40, 0.30},
       {{kTipThumb, 20, 0.9}, {kTipIndex, 15, 0.85}, {kTipMiddle, 15, 0.85},
        {kTipRing, 15, 0.8}, {kTipLittle, 12, 0.7}, {kPalmDistalRadial, 8, 0.5},
        {kPalmDistalUlnar, 8, 0.5}}},
      {"Tip", "tip grip",
       {0.85, 0.35, 0.35, 0.50, 0.90, 0.70, 0.70, 0.70, 0.70, 0.75, 0.75, 0.25, 0.15, 0.15, 0.15, 0.20},
       {{kTipThumb, 30, 0.95}, {kTipIndex, 30, 0.95}}},
      {"PE", "parallel extension grip",
       {0.90, 0.15, 0.05, 0.85, 0.25, 0.80, 0.20, 0.75, 0.20, 0.70, 0.20, 0.35, 0.15, 0.05, 0.25, 0.15},
       {{kTipThumb, 20, 0.9}, {kTipIndex, 12, 0.7}, {kTipMiddle, 12, 0.7},
        {kTipRing, 10, 0.6}}},
      {"Add", "adduction grip",
       {0.80, 0.30, 0.35, 0.40, 0.45, 0.75, 0.70, 0.90, 1.10, 1.00, 1.10, 0.30, 0.15, 0.12, 0.12, 0.28},
       {{kMiddleRadialMiddle, 25, 0.95}, {kMiddleRadialDistal, 20, 0.95}}},
  };
  return classes;
}

}  // namespace ghtk::grasp
