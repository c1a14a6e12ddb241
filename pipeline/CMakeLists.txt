find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)  # sites files (sites.hpp, yaml_document.hpp)
# GeographicLib (Debian ships a pkg-config file, no CMake package) for geodesy.cpp alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
# libpcap reads pcap and pcapng capture files (capture.cpp).
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
# nlohmann-json is header-only and used by state_io.cpp and state_io_tracks.cpp alone: a build-time dependency that the
# installed package does not carry.
radreg_add_library(pipeline
  SOURCES asterix.cpp asterix_cat063.cpp asterix_encode.cpp capture.cpp asterix_framing.cpp asterix_recording.cpp asterix_service.cpp datagram_feed.cpp feed.cpp geodesy.cpp pipeline.cpp pipeline_state.cpp pipeline_tracked.cpp registration.cpp
          reports_csv.cpp sites.cpp state_io.cpp state_io_tracks.cpp unit_check.cpp yaml_document.cpp
  PUBLIC_DEPS radreg::engine radreg::association radreg::graph yaml-cpp
  PRIVATE_DEPS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PkgConfig::GeographicLib PkgConfig::PCAP)
