fuzzygait_add_layer(fuzzy)
