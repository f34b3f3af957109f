find_package(Eigen3 3.3 REQUIRED NO_MODULE)
fuzzygait_add_layer(learn DEPENDS fuzzy LIBS Eigen3::Eigen)
