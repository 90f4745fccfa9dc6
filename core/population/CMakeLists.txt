target_sources(mensura_core PRIVATE AnsurStatistics.cpp AnsurPercentiles.cpp
  BuiltInPopulation.cpp BodySize.cpp)
target_sources(mensura_core PRIVATE
  makehuman/MorphTarget.cpp makehuman/MacroWeights.cpp makehuman/Random.cpp
  makehuman/BaseMesh.cpp makehuman/MorphModel.cpp makehuman/Hm08Landmarks.cpp
  makehuman/Hm08Parts.cpp makehuman/Hm08MeasurementSet.cpp makehuman/AdultSampler.cpp
  makehuman/MakeHumanImporter.cpp makehuman/AnsurComparison.cpp)
target_sources(mensura_core PRIVATE
  synthetic/Profile.cpp synthetic/SdfPrimitives.cpp synthetic/BodyShape.cpp
  synthetic/ZeroLevelSetMesher.cpp synthetic/SurfaceRemesher.cpp synthetic/SegmentMap.cpp
  synthetic/BodyTemplate.cpp synthetic/TemplateLandmarks.cpp synthetic/BodyDeformer.cpp
  synthetic/BodyFitter.cpp synthetic/SubjectSampler.cpp synthetic/SyntheticPopulation.cpp)

# GCC 12 at -O1 (the asan preset) warns maybe-uninitialized inside OpenMesh's own header: its
# PropertyT::push_back copies a default-constructed VectorT, which has no initialiser.
if(MENSURA_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(synthetic/SurfaceRemesher.cpp TARGET_DIRECTORY mensura_core
    PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
