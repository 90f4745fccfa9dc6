#pragma once
// Named landmarks on MakeHuman's hm08 body, as vertex indices of base.obj. Our own work: found
// from the base mesh's geometry (extreme points, plane slices through MakeHuman's joint markers,
// profile corners; see Hm08Landmarks.cpp), not from MakeHuman's measurement code. hm08 is
// exactly mirror-symmetric in x (the body's left is +x), so each left landmark is the mirror
// vertex of the right one.

#include <map>
#include <string>
#include <vector>

namespace mensura::makehuman {

struct Hm08Landmark {
  std::string name; // ISO 7250 / ANSUR II term where there is one
  int right;        // vertex on the right side (x < 0), or the midline vertex
  int left;         // mirror vertex on the left side (x > 0); -1 for a midline landmark
  std::string how;  // how it was found on the base mesh
};

const std::vector<Hm08Landmark>& hm08LandmarkTable();

// name -> vertex; sided landmarks as "<name>_right" and "<name>_left".
std::map<std::string, int> hm08Landmarks();

} // namespace mensura::makehuman
