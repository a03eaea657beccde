softgl_stage(vertex DEPS softgl_core softgl_shade hwy::hwy)
