mensura_add_test(JsonTest SOURCES JsonTest.cpp)
mensura_add_test(CsvTableTest SOURCES CsvTableTest.cpp)
mensura_add_test(MeasurementSetFileTest SOURCES MeasurementSetFileTest.cpp)
mensura_add_test(TrainingSetFileTest SOURCES TrainingSetFileTest.cpp CylinderSet.h)
mensura_add_test(AtomicFileTest SOURCES AtomicFileTest.cpp)
mensura_add_test(ObjFileTest SOURCES ObjFileTest.cpp MeshTestSupport.h)
mensura_add_test(PlyFileTest SOURCES PlyFileTest.cpp MeshTestSupport.h)
mensura_add_test(OffFileTest SOURCES OffFileTest.cpp MeshTestSupport.h)
mensura_add_test(StlFileTest SOURCES StlFileTest.cpp MeshTestSupport.h)
mensura_add_test(MeshFileTest SOURCES MeshFileTest.cpp MeshTestSupport.h)
mensura_add_test(LimitsTest SOURCES LimitsTest.cpp)
mensura_add_test(ModelFileTest SOURCES ModelFileTest.cpp ../../fuzz/SeedModel.cpp LIBRARIES ZLIB::ZLIB)
mensura_add_test(MeshExportTest SOURCES MeshExportTest.cpp MeshTestSupport.h LIBRARIES TinyGLTF::TinyGLTF)
mensura_add_test(FileBytesTest SOURCES FileBytesTest.cpp MeshTestSupport.h)
mensura_add_test(TemporaryPathTest SOURCES TemporaryPathTest.cpp)
mensura_add_test(AtomicFolderTest SOURCES AtomicFolderTest.cpp)
mensura_add_test(UniqueFileNamesTest SOURCES UniqueFileNamesTest.cpp)
mensura_add_test(PredictionParametersJsonTest SOURCES PredictionParametersJsonTest.cpp)
mensura_add_test(MeasurementTargetsFileTest SOURCES MeasurementTargetsFileTest.cpp)

# The committed cylinder set is the output of tools/make-cylinder-set.cpp, kept in step by a test.
add_executable(make-cylinder-set ${PROJECT_SOURCE_DIR}/tools/make-cylinder-set.cpp)
target_link_libraries(make-cylinder-set PRIVATE mensura_core mensura_warnings)
target_include_directories(make-cylinder-set PRIVATE "${PROJECT_SOURCE_DIR}")
add_test(NAME CylinderSetIsItsGeneratorsOutput COMMAND ${CMAKE_COMMAND}
  -DGENERATOR=$<TARGET_FILE:make-cylinder-set> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cylinder-set
  -DCOMMITTED=${MENSURA_TEST_DATA_DIR}/sets/cylinders
  -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareGeneratedSet.cmake)
mensura_add_test(PredictionReportTest SOURCES PredictionReportTest.cpp)
