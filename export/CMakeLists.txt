watercast_module(export DEPS watercast_author OpenVDB::openvdb)
