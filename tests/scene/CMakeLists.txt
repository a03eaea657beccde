# softgl_render: the fuzz entry replayed by isolated_fuzz_replay_test.cpp renders what loads.
softgl_test(scene DEPS softgl_scene softgl_output softgl_render)
