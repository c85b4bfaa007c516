// The built-in scenes of `pourlab sim`, one line each (see scene.hpp).
POURLAB_SCENE(paper)
POURLAB_SCENE(rain)
POURLAB_SCENE(pour)
POURLAB_SCENE(bench)
POURLAB_SCENE(carry)
POURLAB_SCENE(channel)
POURLAB_SCENE(dam)
