lb_add_plugin(NAME lbplugin_ground_zones SOURCES zones_plugin.cpp zones.cpp LIBRARIES lb_plugin_common)
