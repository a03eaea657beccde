softgl_stage(vertex DEPS softgl_core softgl_shade softgl_clip hwy::hwy)
