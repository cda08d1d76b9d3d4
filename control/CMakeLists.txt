file(GLOB LTLC_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ltlc_add_library(control
  SOURCES ${LTLC_CONTROL_SOURCES}
  DEPS ltlc::frontend ltlc::runtime Eigen3::Eigen
  PRIVATE_DEPS SuiteSparse::SPQR SuiteSparse::CHOLMOD Boost::headers)
# SPQR calls LAPACK/BLAS; Debian's libspqr.so records them as DT_NEEDED, but link them
# explicitly for static SuiteSparse builds (cmake/FindSuiteSparse.cmake).
target_link_libraries(ltlc_control PRIVATE SuiteSparse::LAPACK)
