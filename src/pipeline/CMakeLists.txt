softgl_stage(pipeline DEPS softgl_vertex softgl_assembly softgl_clip softgl_cull softgl_raster softgl_texture TBB::tbb hwy::hwy)
