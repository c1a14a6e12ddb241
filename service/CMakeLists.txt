# The network side of `radreg serve`: Boost.Asio sockets and a Boost.Beast HTTP server
# (header-only, from libboost-dev), on one thread of its own.
find_package(Threads REQUIRED)
radreg_add_library(service
  SOURCES service.cpp http.cpp
  PUBLIC_DEPS radreg::pipeline
  PRIVATE_DEPS Boost::headers Threads::Threads)
# The dashboard, served from <prefix>/share/radreg/web once installed.
install(FILES web/index.html web/dashboard.js web/dashboard.css DESTINATION ${CMAKE_INSTALL_DATADIR}/radreg/web)
