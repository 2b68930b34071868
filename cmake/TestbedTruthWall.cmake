# The truth wall as a build fact (README "Conventions", docs/architecture.md).
#
# A walled library is compiled from an *include view*: a folder under the
# build tree that holds, file by file, symbolic links to its own folder's
# files and to the headers of the folders it may see, and nothing else. Its
# sources are compiled through those links and its only project include
# directory is the view, so every spelling of a forbidden #include fails to
# compile: <sim/world.h> and "sim/world.h" are not in the view, and
# "../sim/world.h" or "calib/../sim/world.h" resolve inside the view (the
# links are per file, so ".." never leaves it). Only an absolute path gets
# around a view; tests/check_layering.sh refuses those.
#
#   testbed_walled_library(NAME FOLDER folder [SEES folder...] SOURCES file...
#                          [EXCLUDE_FROM_ALL])
#
# SOURCES are relative to FOLDER. The view is also the library's interface
# include directory, so a walled library that links another sees only that
# one's view; the runner, tests and benchmarks add the source tree
# themselves. testbed_check_walls() then refuses, at configure time, a
# walled library that links (directly or not) a testbed target it may not
# see.

set(TESTBED_VIEWS_DIR ${PROJECT_BINARY_DIR}/include_views)

# Links every C++ file of `folder` into `view`/`folder`, mirrored.
function(_testbed_link_folder view folder)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/${folder}
       ${PROJECT_SOURCE_DIR}/${folder}/*.h ${PROJECT_SOURCE_DIR}/${folder}/*.cc)
  foreach(file IN LISTS files)
    get_filename_component(dir ${view}/${folder}/${file} DIRECTORY)
    file(MAKE_DIRECTORY ${dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${file} ${view}/${folder}/${file} SYMBOLIC)
  endforeach()
endfunction()

function(testbed_walled_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "EXCLUDE_FROM_ALL" "FOLDER" "SEES;SOURCES")
  set(view ${TESTBED_VIEWS_DIR}/${name})
  file(REMOVE_RECURSE ${view})
  foreach(folder IN LISTS arg_FOLDER arg_SEES)
    _testbed_link_folder(${view} ${folder})
  endforeach()
  set(sources)
  foreach(source IN LISTS arg_SOURCES)
    if(IS_ABSOLUTE ${source})  # a probe from elsewhere, compiled as if in FOLDER
      get_filename_component(base ${source} NAME)
      file(CREATE_LINK ${source} ${view}/${arg_FOLDER}/${base} SYMBOLIC)
      list(APPEND sources ${view}/${arg_FOLDER}/${base})
    else()
      list(APPEND sources ${view}/${arg_FOLDER}/${source})
    endif()
  endforeach()
  if(arg_EXCLUDE_FROM_ALL)
    add_library(${name} OBJECT EXCLUDE_FROM_ALL ${sources})
  else()
    add_library(${name} ${sources})
  endif()
  target_include_directories(${name} PUBLIC ${view})
  set_property(TARGET ${name} PROPERTY TESTBED_WALL_SEES ${arg_FOLDER} ${arg_SEES})
  set_property(TARGET ${name} PROPERTY TESTBED_WALL_FOLDER ${arg_FOLDER})
  set_property(GLOBAL APPEND PROPERTY TESTBED_WALLED_TARGETS ${name})
  set(TESTBED_VIEW_${name} ${view}/${arg_FOLDER} PARENT_SCOPE)
endfunction()

# The testbed targets `target` links, directly or through others.
function(_testbed_linked_targets target out)
  set(seen)
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    get_target_property(links ${current} LINK_LIBRARIES)
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    foreach(link IN LISTS links interface)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      if(link MATCHES "^testbed_" AND TARGET ${link} AND NOT link IN_LIST seen)
        list(APPEND seen ${link})
        list(APPEND queue ${link})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# Every walled library may link only walled libraries whose folder it sees.
function(testbed_check_walls)
  get_property(walled GLOBAL PROPERTY TESTBED_WALLED_TARGETS)
  foreach(target IN LISTS walled)
    get_target_property(sees ${target} TESTBED_WALL_SEES)
    _testbed_linked_targets(${target} linked)
    foreach(link IN LISTS linked)
      get_target_property(folder ${link} TESTBED_WALL_FOLDER)
      if(NOT folder OR NOT folder IN_LIST sees)
        message(FATAL_ERROR "truth wall: ${target} links ${link}, but may see only the folders "
                            "${sees} (cmake/TestbedTruthWall.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()
