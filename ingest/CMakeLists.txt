# fsg_ingest: readers and writers of input sequences (files -> engine/frame.h).
# Images are PNG and JPEG through libpng and libjpeg (no OpenCV: its codecs
# made every process load about 140 shared libraries).
add_library(fsg_ingest STATIC
  sequence/image_io.cpp
  sequence/image_decode.cpp
  sequence/image_encode.cpp
  sequence/mask_rle.cpp
  sequence/safe_path.cpp
  sequence/detections_json.cpp
  sequence/fsg_sequence_reader.cpp
  sequence/seven_scenes_reader.cpp
  sequence/colour_registration.cpp
  sequence/sequence_reader.cpp
  sequence/sequence_writer.cpp
  sequence/hhofg_frontend.cpp
  sequence/hhofg_run_reader.cpp
)
add_library(fsg::ingest ALIAS fsg_ingest)
target_include_directories(fsg_ingest PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(fsg_ingest
  PUBLIC fsg_engine
  PRIVATE fsg_io PNG::PNG JPEG::JPEG nlohmann_json::nlohmann_json fsg_warnings)

# Other ingest parts bring their own CMakeLists (the simulator, the pipeline).
foreach(part sim pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
