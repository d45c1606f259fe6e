# Configures, builds and runs tests/package_consumer against BulletHydro_DIR.
# The consumer is built with the library's compiler and sanitizer flags (BHYDRO_SANITIZE): an
# ASan library in a program without the ASan runtime cannot start.
string(REPLACE ";" " " sanitize_flags "${SANITIZE_FLAGS}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DBulletHydro_DIR=${PACKAGE_DIR}
                        -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
                        "-DCMAKE_CXX_FLAGS=${sanitize_flags}" "-DCMAKE_EXE_LINKER_FLAGS=${sanitize_flags}"
                        RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${BINARY}/consumer RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "the consumer did not float the cylinder at its draft")
endif()
