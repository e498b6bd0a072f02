
# Light slab rendering (3.3.1): BM_LightSlabRender/640x480_32x32x256x256_<interpolation>.
add_executable(light_slab_bench light_slab_bench.cc)
target_link_libraries(light_slab_bench PRIVATE rayset_render benchmark::benchmark rayset_warnings)

# Reliability DP against the O(L·D²) scanline optimisation (5.2.1): BM_ReliabilityDp/641/128 …,
# with their ratio printed.
add_executable(stereo_bench stereo_bench.cc)
target_link_libraries(stereo_bench PRIVATE rayset_stereo benchmark::benchmark rayset_warnings)

# Aloe density–error curves of unambiguous matching and OpenCV StereoSGBM (docs/stereo.md).
add_executable(stereo_compare stereo_compare.cc)
target_link_libraries(stereo_compare PRIVATE rayset_stereo opencv_calib3d opencv_imgcodecs
                                             rayset_warnings)

# rayset_bench: the Google Benchmark kernels that share one main, one file per measured thing.
# Scene ray tracing: BM_PrimaryRays/640x480 through a 100k-triangle mesh on 2 threads.
add_executable(rayset_bench scene_bench.cc)
target_link_libraries(rayset_bench PRIVATE rayset_scene benchmark::benchmark_main rayset_warnings)

# Spiral texture rendering (4.2.5) at 640x480, the bunny at k = 1/24:
# BM_SpiralRenderViewIndependent and BM_SpiralRenderFull, /threads:1 and /threads:2.
add_executable(spiral_bench spiral_bench.cc)
target_link_libraries(spiral_bench PRIVATE rayset_spiral benchmark::benchmark rayset_warnings)

# Spiral textures against ray-traced truth (docs/spiral.md): PSNR with and without the
# view-dependent part, raw / palette / VQ, sizes beside a two-plane light slab.
add_executable(spiral_eval spiral_eval.cc)
target_link_libraries(spiral_eval PRIVATE rayset_spiral rayset_warnings)

# Camera field rendering (6.3.3): BM_CameraFieldRender/640x480_4x4/<method> on 2 threads, and
# BM_CameraFieldLoad/16x640x480 (docs/camera_field.md).
add_executable(camera_field_bench camera_field_bench.cc)
target_link_libraries(camera_field_bench PRIVATE rayset_render benchmark::benchmark_main
                                                 rayset_warnings)

# OCCM rendering (4.1.3) at the Happy Buddha sampling, 175 x 540 x 336, against ray tracing the
# same views: BM_OccmRender and BM_RayTraceView/{far_telephoto,middle,close_wide}/threads:{1,2}
# (docs/occm.md).
add_executable(occm_bench occm_bench.cc)
target_link_libraries(occm_bench PRIVATE rayset_render rayset_scene benchmark::benchmark_main
                                         rayset_warnings)

# Every camera-field method on fields with held-out views: a table of PSNR per field and the
# worst views' pictures. `cmake --build build --target povray_bench` renders the POV-Ray fields
# of bench/povray/fields.txt (needs Debian's povray and povray-examples), computes their
# disparities with `rayset mvs` and prints the table (scripts/povray_bench.sh).
add_executable(field_table field_table.cc)
target_link_libraries(field_table PRIVATE rayset_render rayset_warnings)
add_custom_target(
  povray_bench
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/povray_bench.sh ${PROJECT_BINARY_DIR}/povray_bench
  DEPENDS field_table rayset
  USES_TERMINAL)
