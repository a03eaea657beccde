softgl_stage(texture DEPS softgl_core)
