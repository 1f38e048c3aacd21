#include "model/bodies/wall_contact_state.hpp"

namespace sphwall {

contract::WallContactState classify_contact(const OutlineContactResult& contact) {
  using S = contract::WallContactState;
  enum : unsigned { kHeel = 1, kToe = 2, kFrontTop = 4, kBackTop = 8, kOther = 16 };
  unsigned touching = 0;
  bool sliding = false;
  for (const ContactPoint& p : contact.points) {
    if (p.normal_force <= 0.0) continue;
    touching |= p.body_vertex >= 0 && p.body_vertex < 4 ? 1u << p.body_vertex : kOther;
    sliding = sliding || p.sliding;
  }
  switch (touching) {
    case 0:
      return S::None;
    case kHeel | kToe:
      return sliding ? S::BaseSliding : S::BaseSticking;
    case kToe:
      return S::HeelLifted;
    case kHeel:
      return S::ToeLifted;
    case kToe | kFrontTop:
      return S::LyingOnFace;
    case kHeel | kBackTop:
      return S::LyingOnBack;
    default:
      return S::OtherContact;
  }
}

contract::WallContactState classify_soil_base(const BaseLoad& base) {
  using S = contract::WallContactState;
  if (!(base.normal > 0.0)) return S::None;
  constexpr double kLifted = 0.01;  // share of the normal load
  if (base.heel_normal < kLifted * base.normal) return S::HeelLifted;
  if (base.toe_normal < kLifted * base.normal) return S::ToeLifted;
  return base.sliding_normal > 0.5 * base.normal ? S::BaseSliding : S::BaseSticking;
}

}  // namespace sphwall
