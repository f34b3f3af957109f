fuzzygait_add_test(test_render
  SOURCES test_plot.cpp test_filmstrip.cpp test_stick_figure.cpp test_controller_plots.cpp
  LIBS fuzzygait_render)
