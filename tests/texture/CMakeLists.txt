softgl_test(texture DEPS softgl_texture)
