fuzzygait_add_layer(training DEPENDS gait motion learn)
