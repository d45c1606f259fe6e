# Finds the Debian packages bullet-hydro builds on and wraps them as imported targets.
# Used both by the build and by installed BulletHydroConfig.cmake.
include(CMakeFindDependencyMacro)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# Debian ships Bullet's double-precision build as BulletConfig-float64.cmake, with paths
# relative to BULLET_ROOT_DIR and no imported targets: make one.
if(NOT TARGET BulletHydroDeps::Bullet)
  find_file(BHYDRO_BULLET_F64_CONFIG BulletConfig-float64.cmake
            PATHS /usr/lib/x86_64-linux-gnu/cmake/bullet /usr/lib/cmake/bullet /usr/lib64/cmake/bullet
                  ${CMAKE_LIBRARY_ARCHITECTURE}/cmake/bullet
            PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/bullet)
  if(NOT BHYDRO_BULLET_F64_CONFIG)
    message(FATAL_ERROR "bullet-hydro needs Bullet's double-precision build (BulletConfig-float64.cmake from libbullet-dev)")
  endif()
  include(${BHYDRO_BULLET_F64_CONFIG})
  add_library(BulletHydroDeps::Bullet INTERFACE IMPORTED)
  set(_bhydro_bullet_libs "")
  foreach(_lib LinearMath BulletCollision BulletDynamics)
    find_library(BHYDRO_${_lib}_F64 NAMES ${_lib}-float64 HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
    list(PREPEND _bhydro_bullet_libs ${BHYDRO_${_lib}_F64})
  endforeach()
  set_target_properties(BulletHydroDeps::Bullet PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "BT_USE_DOUBLE_PRECISION"
    INTERFACE_LINK_LIBRARIES "${_bhydro_bullet_libs}")
endif()

find_package(assimp REQUIRED)

# netCDF-C (libnetcdf-dev) reads Capytaine's datasets, NetCDF3 classic and NetCDF4 alike.
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::NETCDF)
  pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
endif()
