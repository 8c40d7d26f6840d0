/**
 * @class   vtkPiecewiseProjectedTetrahedraGPU
 * @brief   The OpenGL side of vtkPiecewiseProjectedTetrahedraMapper: its
 *          buffers, textures, programs and framebuffers, and the draw.
 *
 * Private helper of the mapper (not a vtkObject, not installed). It owns
 * every OpenGL resource of the mapper and the render's OpenGL phases, in
 * the order the mapper calls them:
 *
 * - Upload(): the slabs' vertex records (vtkPiecewiseSlabGeometry; only when
 *   they were rebuilt) and the frame's index buffer;
 * - PrepareKernelTables(): the kernel's tables as textures (PsiTable: the
 *   shared beta table; pre-integration: T and T C / alpha), from the
 *   integrator's description, and the uniforms that map onto them;
 * - CaptureSceneDepth(): the renderer's depth buffer (a multisampled one
 *   resolved by a blit) for rays that end at opaque geometry;
 * - ReadyProgram(): the kernel's shader variant and its vertex attributes;
 * - Draw(): the float framebuffer of the renderer's size, the uniforms, the
 *   back faces of the slabs blended back to front with premultiplied over;
 * - ReadImage(): the float framebuffer into GetImage();
 * - Composite(): the float image onto the render window (premultiplied over).
 *
 * Reports nothing itself: failures are returned for the mapper to report.
 */
#ifndef vtkPiecewiseProjectedTetrahedraGPU_h
#define vtkPiecewiseProjectedTetrahedraGPU_h

#include "vtkNew.h"         // For the resources
#include "vtkType.h"        // For vtkMTimeType
#include "vtkWeakPointer.h" // For the image's window

#include <cstdint> // For the index types
#include <memory>  // For the shared Psi table
#include <vector>  // For the arrays

class vtkImageData;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPiecewiseSlabGeometry;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;
struct vtkPiecewiseIntegratorDescription;

class vtkPiecewiseProjectedTetrahedraGPU
{
public:
  vtkPiecewiseProjectedTetrahedraGPU();
  ~vtkPiecewiseProjectedTetrahedraGPU();

  /// The camera and the volume's matrix in the mesh's local frame (the
  /// input minus vtkPiecewiseSlabGeometry::GetShift()), for one frame.
  struct View
  {
    int Size[2] = { 0, 0 };   // the renderer's tiled size
    int Origin[2] = { 0, 0 }; // and its origin in the window
    bool Parallel = false;
    bool NearClip = false; // some of the mesh is in front of the near plane
    bool Mirrored = false; // the volume's matrix reverses orientation
    double Eye[4] = { 0.0, 0.0, 0.0, 1.0 };
    double Direction[4] = { 0.0, 0.0, 1.0, 0.0 }; // of projection
    float DeviceMatrix[16];                        // local to device, column-major
    float NearPlane[4];     // n.x + d >= 0 in front of the near plane
    float LengthScale = 0.0f; // > 0: the matrix is a similarity of this scale
    float LengthMatrix[9];    // else local to world lengths, column-major
  };

  /// Upload the slabs when `geometry` rebuilt them since the last upload,
  /// and this frame's triangles.
  void Upload(const vtkPiecewiseSlabGeometry& geometry, const std::vector<std::uint32_t>& indices);

  /**
   * The tables of `kernel` (KERNEL_PSI_TABLE, KERNEL_PRE_INTEGRATION; none
   * for the others) from `described`; the pre-integration tables are
   * uploaded again when `preKey` or `integrator` change.
   */
  void PrepareKernelTables(vtkOpenGLRenderWindow* renWin, int kernel,
    const vtkPiecewiseIntegratorDescription& described, vtkMTimeType preKey,
    const void* integrator);

  /// The renderer's depth in the view's viewport into the scene-depth
  /// texture: 1 captured, 0 the framebuffer has no depth (nothing
  /// occludes), -1 it cannot be read.
  int CaptureSceneDepth(vtkOpenGLRenderWindow* renWin, const View& view);

  /// The shader variants of one frame: llvmpipe runs both sides of every
  /// branch, so the kernel and each option is a #define.
  struct Variant
  {
    int Kernel = 0;
    bool Parallel = false;
    bool NearClip = false;
    bool LengthScale = false; // a similarity transform
    bool SceneDepth = false;  // rays end at opaque geometry
    bool DirectColor = false; // dependent components
    bool TwoFields = false;   // two dependent components
    bool StepColors = false;  // a discretized colour map walked per fragment
    bool WalkModel = false;   // whole cells walking the model's intervals
  };
  /// The program of `variant`, its vertex attributes bound to the slabs'
  /// records of `vertexFloats` floats; nullptr if it did not compile.
  vtkShaderProgram* ReadyProgram(
    vtkOpenGLRenderWindow* renWin, const Variant& variant, int vertexFloats);

  /// What Draw() needs beyond the view and the program.
  struct Frame
  {
    vtkShaderProgram* Program = nullptr;
    int IndexCount = 0;
    /// The model's constant values below and above its breakpoints.
    float Below[4], Above[4];
    /// A discretized colour map's bin colours (RGB) over StepRange, or nullptr.
    const std::vector<float>* StepColors = nullptr;
    double StepRange[2] = { 0.0, 1.0 };
    /// The model's intervals for Variant::WalkModel as a 3-row RGBA texture
    /// (intervals -1..n-1 in columns 0..n; rows: value, slope, (x0, lower,
    /// upper, 0)), or nullptr.
    const std::vector<float>* ModelIntervals = nullptr;
    bool SceneDepth = false;
  };
  /// Draw the frame's triangles into the float framebuffer (cleared).
  void Draw(vtkOpenGLRenderWindow* renWin, const View& view, const Frame& frame);

  /// Read the float framebuffer into GetImage() when a Draw() left it unread.
  void ReadImage();
  /// The float image of the last Draw() (see the mapper's GetFloatImage()).
  vtkImageData* GetImage() { return this->Image; }
  /// Empty the float image (a render that draws nothing).
  void ClearImage();

  /// Composite the float framebuffer onto the window's: premultiplied over.
  void Composite(vtkOpenGLRenderWindow* renWin);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkPiecewiseProjectedTetrahedraGPU(const vtkPiecewiseProjectedTetrahedraGPU&) = delete;
  void operator=(const vtkPiecewiseProjectedTetrahedraGPU&) = delete;
  /// The slabs' vertex attributes for a new program (the record's vec4s).
  void BindAttributes(vtkShaderProgram* program, bool directColor, bool twoFields, int vertexFloats);

  // The slabs and this frame's order.
  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLBufferObject> IBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* VAOProgram = nullptr;
  bool SlabsUploaded = false;
  std::uint64_t UploadedSlabVersion = 0;

  // Kernel tables and the uniforms that address them.
  vtkNew<vtkTextureObject> PsiTexture;
  std::shared_ptr<const std::vector<float>> PsiTable;
  vtkNew<vtkTextureObject> PreTauTexture;
  vtkNew<vtkTextureObject> PreColorTexture;
  vtkMTimeType PreKey = 0;
  const void* PreIntegrator = nullptr;
  vtkTextureObject* FramePsiTexture = nullptr; // this frame's, or nullptr
  vtkTextureObject* FramePreTau = nullptr;
  vtkTextureObject* FramePreColor = nullptr;
  float PsiSize[2] = { 2.0f, 2.0f };
  float PreAxes[4] = { 0.0f, 1.0f, 1.0f, 2.0f };
  float PreLengths[4] = { 0.0f, 1.0f, 2.0f, 1.0f };

  // A discretized colour map's bins (the texture), as last uploaded.
  vtkNew<vtkTextureObject> StepTexture;
  std::vector<float> UploadedStepColors;
  // The model's intervals (walked per fragment), as last uploaded.
  vtkNew<vtkTextureObject> ModelTexture;
  std::vector<float> UploadedModelIntervals;

  // The opaque geometry's depth, this frame. A multisampled depth buffer
  // cannot be copied into a texture: it is resolved by a blit into
  // SceneDepthFBO (SceneDepth its depth, a colour texture for
  // completeness), whose depth format matches the source.
  vtkNew<vtkTextureObject> SceneDepth;
  vtkNew<vtkOpenGLFramebufferObject> SceneDepthFBO;
  vtkNew<vtkTextureObject> SceneDepthColor;
  int SceneDepthFormat[3] = { -1, 0, 0 }; // the source's (bits, float, stencil bits)

  // The float framebuffer, the composite pass, and the image read back.
  vtkNew<vtkOpenGLFramebufferObject> FBO;
  int FBOSize[2] = { 0, 0 };
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkNew<vtkImageData> Image;
  vtkWeakPointer<vtkOpenGLRenderWindow> ImageWindow;
  bool ImageStale = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseProjectedTetrahedraGPU.h
