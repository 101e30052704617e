foreach(dir common io frontend submap backend loop pipeline)
  add_subdirectory(${dir})
endforeach()
