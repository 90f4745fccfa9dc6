target_sources(mensura_core PRIVATE BodyMeasurements.cpp)
target_sources(mensura_core PRIVATE
  makehuman/MorphTarget.cpp makehuman/MacroWeights.cpp makehuman/Random.cpp
  makehuman/BaseMesh.cpp makehuman/MorphModel.cpp makehuman/Hm08Landmarks.cpp
  makehuman/Hm08Parts.cpp makehuman/Hm08MeasurementSet.cpp makehuman/AdultSampler.cpp
  makehuman/MakeHumanImporter.cpp makehuman/AnsurComparison.cpp)
