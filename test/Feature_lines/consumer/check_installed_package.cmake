# ctest package_consumer: installs the package's development component into PREFIX (emptied first),
# then configures, builds and runs the consumer project against it, with the package found only
# through CMAKE_PREFIX_PATH.
#   cmake -DBUILD_DIR=... -DPREFIX=... -DCONSUMER_SOURCE=... -DCONSUMER_BUILD=... -DCXX=... [-DLAUNCHER=...] -P check_installed_package.cmake
foreach(v BUILD_DIR PREFIX CONSUMER_SOURCE CONSUMER_BUILD CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_installed_package: -D${v}=... is missing")
  endif()
endforeach()

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_installed_package: ${name} failed (${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component development)
foreach(f CGAL_Feature_linesConfig.cmake CGAL_Feature_linesConfigVersion.cmake)
  if(NOT EXISTS ${PREFIX}/lib/cmake/CGAL_Feature_lines/${f})
    message(FATAL_ERROR "check_installed_package: the install wrote no lib/cmake/CGAL_Feature_lines/${f}")
  endif()
endforeach()
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
step("configure" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DCMAKE_PREFIX_PATH=${PREFIX})
file(STRINGS ${CONSUMER_BUILD}/CMakeCache.txt found REGEX "^CGAL_Feature_lines_DIR:")
if(NOT found MATCHES "${PREFIX}/lib/cmake/CGAL_Feature_lines$")
  message(FATAL_ERROR "check_installed_package: the consumer found another copy of the package (${found})")
endif()
step("build" ${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
step("run" ${CONSUMER_BUILD}/consumer)
