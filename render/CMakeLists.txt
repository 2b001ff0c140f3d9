watercast_module(render DEPS watercast_author embree)
