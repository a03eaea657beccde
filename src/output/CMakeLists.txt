softgl_stage(output DEPS softgl_core PkgConfig::SPNG hwy::hwy)
