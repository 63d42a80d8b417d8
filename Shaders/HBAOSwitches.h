// The one list of shader switches, read by the GLSL (HBAOCommon.glsl declares them), the C++ core
// (Source/Core/ShaderVariants.h: their values for a frame, the Vulkan specialisation table and
// the GL defines) and Shaders/CMakeLists.txt (the modules and their variants).
#ifndef HBAO_SWITCHES_H
#define HBAO_SWITCHES_H

// Switches that change values, not resource types: X(id, type, name, default). Vulkan specialises
// one SPIR-V module on them (constant_id = id); GL defines name##_VALUE before compiling. A switch
// that is off compiles its logic out.
#define HBAO_SPECIALISED_SWITCHES(X)                                              \
    X(0, int, HBAO_DEPTH_TYPE, 0) /* 0 hardware, 1 sub-range, 2 view depths */    \
    X(1, bool, HBAO_ORTHOGRAPHIC, false)                                          \
    X(2, bool, HBAO_DUAL_LAYER, false)                                            \
    X(3, bool, HBAO_CLAMP_TO_BORDER, false)                                       \
    X(4, int, HBAO_STEP_COUNT, 4)                                                 \
    X(5, bool, HBAO_FOREGROUND_AO, false)                                         \
    X(6, bool, HBAO_BACKGROUND_AO, false)                                         \
    X(7, bool, HBAO_DEPTH_THRESHOLD, false)                                       \
    X(8, int, HBAO_BLUR_RADIUS, 4) /* 0: no blur */                               \
    X(9, bool, HBAO_SHARPNESS_PROFILE, false)                                     \
    X(10, bool, HBAO_INPUT_NORMALS, false)                                        \
    X(11, int, HBAO_BLEND_MODE, 0)        /* 0 overwrite RGB, 1 multiply RGB */   \
    X(12, int, HBAO_RENDER_MASK, 0)       /* RenderMask */                        \
    X(13, bool, HBAO_WRITE_OUTPUT, false) /* this pass writes the output */       \
    X(14, int, HBAO_BLUR_AXIS, 0)         /* 0 BlurX, 1 BlurY, 2 both (BlurXY) */ \
    X(15, int, HBAO_OUTPUT_SAMPLES, 1)                                            \
    X(16, bool, HBAO_FP16_DEPTH, true) /* the slices are R16F */

// Switches that change a resource's type, which SPIR-V cannot specialise: one module each,
// compiled at build time for Vulkan (defines on GL). A module that reads the application's
// inputs has a variant for multisampled ones (HBAO_MSAA_INPUT, name suffix _msin); one that
// stores the output has one per output format (HBAO_OUTPUT_FORMAT, suffix _<format>) and one for
// a multisampled output (HBAO_OUTPUT_MS, suffix _msout). X(module, reads inputs, stores output):
// Shaders/<module>.comp. Shaders/CMakeLists.txt reads these two lists as text.
#define HBAO_SHADER_MODULES(X)  \
    X(LinearizeDepth, 1, 0)     \
    X(ReconstructNormals, 0, 0) \
    X(CoarseAO, 1, 1)           \
    X(ReinterleaveAO, 0, 1)     \
    X(BlurAO, 0, 1)             \
    X(DebugNormals, 1, 1)
#define HBAO_OUTPUT_FORMATS(X) X(rgba8) X(rgba16f) X(rgba32f)

#endif  // HBAO_SWITCHES_H
