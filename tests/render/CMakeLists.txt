fuzzygait_add_test(test_render
  SOURCES test_plot.cpp test_filmstrip.cpp test_stick_figure.cpp test_controller_plots.cpp test_cli_plot_render.cpp test_walk_folder.cpp test_view3d.cpp
  LIBS fuzzygait_render)
