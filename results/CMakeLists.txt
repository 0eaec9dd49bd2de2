find_package(nlohmann_json 3 REQUIRED)
# The result files' formats need the scene types (obstacles of scene.json) and nothing above them:
# planner, scenarios, render and cli all read or write through this module.
vleader_module(NAME results DEPS vleader::scene PRIVATE_DEPS nlohmann_json::nlohmann_json)
