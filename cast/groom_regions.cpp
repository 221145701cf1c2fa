// The default groom of the generated cast: where each region grows and how it is combed.

#include <algorithm>

#include "cast/costume_pattern.h"
#include "cast/groom.h"
#include "cast/lion_head.h"

namespace liondance::cast {

using anim::smooth5;

namespace {

// 1 below `edge - soft`, 0 above `edge`, smooth between.
double below(double x, double edge, double soft) {
  return 1.0 - smooth5((x - (edge - soft)) / soft);
}

}  // namespace

std::vector<GroomRegion> default_groom_regions() {
  return default_groom_regions(default_costume_scheme());
}

std::vector<GroomRegion> default_groom_regions(const CostumeScheme& scheme) {
  std::vector<GroomRegion> regions;

  // The mane: over the back, top and sides of the head, behind the face, combed back and down.
  GroomRegion mane;
  mane.name = "mane";
  mane.material = "fur_mane";
  mane.member = "costume";
  mane.primitive = "lion_head";
  mane.frame_joint = "lion_head";
  mane.mask = [](const EmitterPoint& q) {
    return below(q.local.x, 0.16, 0.08) * (1.0 - below(q.local.z, -0.06, 0.08));
  };
  mane.density = 260000;
  mane.length = 0.24;
  mane.comb = {-1.0, 0.0, -0.5};
  mane.comb_weight = 0.45;
  mane.droop = 0.45;
  mane.clump = 0.6;
  mane.curl_radius = 0.006;
  mane.curl_turns = 1.5;
  mane.radius_root = 0.0007;
  mane.radius_tip = 0.00015;
  mane.colour = scheme.fur;
  regions.push_back(mane);

  // The beard: under the lower jaw, hanging down and a little forward; it opens with the jaw.
  GroomRegion beard = mane;
  beard.name = "beard";
  beard.material = "fur_beard";
  beard.primitive = "lion_jaw";
  beard.mask = [](const EmitterPoint& q) {
    return below(q.local.z, kHeadShape.jaw_centre.z, 0.02) * (1.0 - below(q.local.x, 0.0, 0.05));
  };
  beard.density = 300000;
  beard.length = 0.16;
  beard.comb = {0.3, 0.0, -1.0};
  beard.comb_weight = 0.8;
  beard.droop = 0.2;
  beard.clump = 0.5;
  beard.curl_radius = 0.004;
  beard.curl_turns = 1.0;
  regions.push_back(beard);

  // Eyebrows: short, up and back over the brows.
  GroomRegion brows = mane;
  brows.name = "eyebrows";
  brows.material = "fur_eyebrows";
  brows.primitive = "lion_brows";
  brows.mask = {};
  brows.density = 200000;
  brows.length = 0.07;
  brows.comb = {-0.6, 0.0, 1.0};
  brows.comb_weight = 0.75;
  brows.droop = 0.15;
  brows.clump = 0.6;
  brows.curl_radius = 0.0;
  brows.radius_root = 0.0005;
  regions.push_back(brows);

  // The cloth's edge fringe: along both hems of the body cloth, hanging down.
  GroomRegion fringe;
  fringe.name = "fringe";
  fringe.material = "fur_fringe";
  fringe.member = "costume";
  fringe.primitive = "lion_cloth";
  fringe.mask = [](const EmitterPoint& q) {
    return std::max(below(q.v, 0.05, 0.01), 1.0 - below(q.v, 0.96, 0.01));
  };
  fringe.density = 320000;
  fringe.length = 0.12;
  fringe.comb = {0, 0, -1};
  fringe.comb_weight = 0.9;
  fringe.droop = 0.2;
  fringe.clump = 0.3;
  fringe.curl_radius = 0.003;
  fringe.curl_turns = 2.0;
  fringe.colour = scheme.fringe;
  regions.push_back(fringe);

  // The tail tuft: the outer half of the tail, streaming out along it.
  GroomRegion tail = fringe;
  tail.name = "tail";
  tail.material = "fur_tail";
  tail.primitive = "lion_tail";
  tail.mask = [](const EmitterPoint& q) { return 1.0 - below(q.v, 0.5, 0.1); };
  tail.density = 250000;
  tail.length = 0.22;
  tail.comb = {-1.0, 0.0, -0.6};
  tail.comb_weight = 0.7;
  tail.droop = 0.3;
  tail.clump = 0.7;
  tail.curl_radius = 0.005;
  tail.curl_turns = 1.0;
  tail.colour = scheme.fur;
  regions.push_back(tail);

  // The dancers' trouser fur: the lower legs, hanging over the shoes.
  for (const char* who : {"head_dancer", "tail_dancer"}) {
    GroomRegion legs;
    legs.name = std::string("trousers.") + who;
    legs.material = "fur_trousers";
    legs.member = who;
    legs.primitive = "trousers";
    legs.mask = [](const EmitterPoint& q) { return below(q.position.z, 0.55, 0.1); };
    legs.density = 110000;
    legs.length = 0.07;
    legs.comb = {0, 0, -1};
    legs.comb_weight = 0.7;
    legs.droop = 0.3;
    legs.clump = 0.3;
    legs.curl_radius = 0.002;
    legs.curl_turns = 1.5;
    legs.radius_root = 0.0005;
    legs.colour = scheme.fringe;
    regions.push_back(legs);
  }
  return regions;
}

}  // namespace liondance::cast
