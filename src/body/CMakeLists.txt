fuzzygait_add_layer(body)
