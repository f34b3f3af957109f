find_package(nlohmann_json 3 REQUIRED)
fuzzygait_add_layer(motion DEPENDS body world LIBS nlohmann_json::nlohmann_json)
