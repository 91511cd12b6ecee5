gw_add_test(unit_common LABEL unit
  SOURCES common/test_scene.cpp common/test_h5_file.cpp
  LIBS gw_common gw_hdf5)
