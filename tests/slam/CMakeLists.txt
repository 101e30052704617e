foreach(dir common io frontend submap backend loop metrics pipeline)
  add_subdirectory(${dir})
endforeach()
