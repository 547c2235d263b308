tmdfe_add_test(model_updating_test model_updating_test.cpp LIBS tmdfe::model_updating)
