#include "core/population/makehuman/Hm08Landmarks.h"

namespace mensura::makehuman {

// Found once with throw-away scripts (base.obj units dm, y up, facing +z, body's right at -x;
// "joint" is the centre of MakeHuman's joint-* marker cube of that name, which the targets move
// with the skeleton). Each rule below gives a point on a body; since a fixed vertex slides
// against such a point when the targets reshape the body, each index is the vertex closest on
// average to its rule's point over ten reference bodies (young average man and woman, and men
// and women with more muscle and weight, less weight, older, taller/shorter), not just on the
// androgynous base. Mean distances there: 0-9 mm for most, 10-21 mm where the rule's point
// slides along a flat side (acromion 14, trochanterion 21, thelion 17, arm ring 10-14). The
// axilla, only used to cut the arm off on the base mesh, is taken on the base mesh. The test
// MakeHumanLandmarksTest checks mirror pairs and that the landmarks stay sensible on sampled
// bodies.
const std::vector<Hm08Landmark>& hm08LandmarkTable() {
  static const std::vector<Hm08Landmark> table{
      // Midline (x = 0).
      {"top_of_head", 881, -1, "highest vertex (ISO 'vertex')"},
      {"crotch", 4376, -1,
       "where the midline between the legs crosses the coronal plane of the hip joints"},
      {"omphalion", 4121, -1, "navel: deepest point of the front midline between y 1 and 3 dm"},
      {"cervicale", 858, -1, "back midline vertex at the height of the neck joint (C7-T1)"},
      {"suprasternale", 1522, -1, "front midline: where the neck profile turns onto the sternum"},
      {"infrathyroid", 803, -1,
       "front midline of the neck, three quarters of the way from suprasternale to the throat"},
      {"throat", 797, -1, "front midline: where the underside of the chin meets the neck"},
      {"inion", 854, -1, "back midline: where the neck profile turns onto the skull"},
      {"glabella_above", 227, -1, "front midline just above the brow ridges"},
      {"opisthocranion", 5389, -1, "most posterior vertex of the head"},
      // Arms.
      {"acromion", 1604, 8276,
       "top contour of the coronal slice through the shoulder joint, above the lateral edge of "
       "the humeral head (11.5% of the joint's distance from the midline lateral of it)"},
      {"trapezius", 1505, 8189,
       "same contour, walking out from the neck: first point flatter than 45 degrees"},
      {"axilla", 1663, 8335,
       "apex of the arm-torso gap in the coronal slice through the shoulder joint"},
      {"radiale", 3389, 10057,
       "elbow: most lateral point (frontal plane) of the slice through the elbow joint "
       "perpendicular to the upper arm"},
      {"stylion", 3771, 10438,
       "wrist: point of the slice through the wrist joint (perpendicular to the forearm) "
       "farthest towards the thumb"},
      {"arm_mid_front", 3762, 10429,
       "front of the slice perpendicular to the upper arm halfway from acromion to radiale; "
       "also the biceps point"},
      {"arm_mid_lateral", 1704, 8376, "lateral point of the same slice"},
      {"arm_mid_back", 1706, 8378, "back of the same slice"},
      {"arm_mid_medial", 1709, 8381, "medial point of the same slice"},
      // Trunk.
      {"thelion", 1882, 8554,
       "chest point: most anterior vertex of the chest between the shoulder joint and 0.8 dm "
       "below the upper spine joint"},
      {"buttock_point", 4218, 10854, "most posterior vertex within 1 dm of the hip joints' height"},
      {"trochanterion", 4289, 10919,
       "most lateral point of the horizontal slice at the hip joint's height"},
      // Legs.
      {"gluteal_furrow", 4263, 10894,
       "back of the thigh in the sagittal plane of the buttock point, 1.5% of stature below "
       "the crotch, where the buttock's underside meets the thigh"},
      {"midpatella", 4624, 11242,
       "most anterior point of the slice through the knee joint (perpendicular to the leg)"},
      {"lateral_femoral_epicondyle", 4627, 11245, "most lateral point of the same knee slice"},
      {"popliteal", 4641, 11259, "most posterior point of the same knee slice"},
      {"medial_femoral_epicondyle", 4637, 11255, "most medial point of the same knee slice"},
      {"calf_point", 4721, 11339,
       "most posterior point of the horizontal slice of largest lower-leg girth"},
      {"lateral_malleolus", 4826, 11444,
       "most lateral point of the slice through the ankle joint perpendicular to the shank"},
      {"pternion", 5867, 12464, "most posterior vertex of the foot (heel)"},
      {"acropodion", 4933, 11551, "most anterior vertex of the foot (tip of the big toe)"},
  };
  return table;
}

std::map<std::string, int> hm08Landmarks() {
  std::map<std::string, int> out;
  for (const Hm08Landmark& l : hm08LandmarkTable()) {
    if (l.left < 0) {
      out[l.name] = l.right;
    } else {
      out[l.name + "_right"] = l.right;
      out[l.name + "_left"] = l.left;
    }
  }
  return out;
}

} // namespace mensura::makehuman
