namespace gw::dem { const char* engine_name() { return "grainwave-dem"; } }
