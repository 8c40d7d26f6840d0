// vtkPiecewiseProjectedTetrahedraGPU: the mapper's OpenGL resources and its
// OpenGL phases (see the header): upload, kernel tables, scene depth,
// program, draw into the float framebuffer, read-back, composite.
#include "vtkPiecewiseProjectedTetrahedraGPU.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkPiecewiseIntegratorDescription.h"
#include "vtkPiecewiseLinearKernelFits.h"
#include "vtkPiecewiseProjectedTetrahedraShaders.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseSlabGeometry.h"

#include <algorithm>
#include <string>
#include <utility>

namespace Shaders = vtkPiecewiseProjectedTetrahedraShaders;

namespace
{
/// Release a texture's storage and set its sampling: `filter` both ways,
/// clamped to the edge on every axis (the kernels' tables and the depth).
void ResetTexture(vtkTextureObject* t, vtkOpenGLRenderWindow* renWin, int filter)
{
  t->SetContext(renWin);
  t->ReleaseGraphicsResources(renWin);
  t->ResetFormatAndType();
  t->SetMinificationFilter(filter);
  t->SetMagnificationFilter(filter);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetWrapR(vtkTextureObject::ClampToEdge);
}
} // namespace

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraGPU::vtkPiecewiseProjectedTetrahedraGPU() = default;

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraGPU::~vtkPiecewiseProjectedTetrahedraGPU() = default;

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::Upload(
  const vtkPiecewiseSlabGeometry& geometry, const std::vector<std::uint32_t>& indices)
{
  // The slabs' vertices (static until they are rebuilt) and this frame's order.
  if (!this->SlabsUploaded || this->UploadedSlabVersion != geometry.GetSlabVersion())
  {
    this->VBO->Upload(geometry.GetVertices(), vtkOpenGLBufferObject::ArrayBuffer);
    this->SlabsUploaded = true;
    this->UploadedSlabVersion = geometry.GetSlabVersion();
  }
  this->IBO->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer);
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::PrepareKernelTables(vtkOpenGLRenderWindow* renWin,
  int kernel, const vtkPiecewiseIntegratorDescription& described, vtkMTimeType preKey,
  const void* integrator)
{
  // Defaults (unused by the other kernels).
  this->PsiSize[0] = this->PsiSize[1] = 2.0f;
  const float preAxes[4] = { 0.0f, 1.0f, 1.0f, 2.0f };
  const float preLengths[4] = { 0.0f, 1.0f, 2.0f, 1.0f };
  std::copy(preAxes, preAxes + 4, this->PreAxes);
  std::copy(preLengths, preLengths + 4, this->PreLengths);
  this->FramePsiTexture = this->FramePreTau = this->FramePreColor = nullptr;
  if (kernel == vtkPiecewiseRayIntegrator::KERNEL_PSI_TABLE)
  {
    const int* size = described.PsiTableSize; // TableSize, or the size TableTolerance chose
    const auto& table = described.PsiTable;
    if (table != this->PsiTable)
    {
      this->PsiTable = table;
      vtkTextureObject* t = this->PsiTexture;
      ResetTexture(t, renWin, vtkTextureObject::Linear);
      // beta[i * NR + j]: rows along w (NG), columns along q (NR).
      t->Create2DFromRaw(size[1], size[0], 1, VTK_FLOAT, const_cast<float*>(table->data()));
    }
    this->PsiSize[0] = static_cast<float>(size[1]);
    this->PsiSize[1] = static_cast<float>(size[0]);
    this->FramePsiTexture = this->PsiTexture;
  }
  else if (kernel == vtkPiecewiseRayIntegrator::KERNEL_PRE_INTEGRATION)
  {
    const int n = described.TableScalarResolution, nk = described.TableLengthResolution;
    if (preKey != this->PreKey || this->PreIntegrator != integrator)
    {
      this->PreKey = preKey;
      this->PreIntegrator = integrator;
      // The hardware's (tri)linear filter is the lookup's interpolation.
      ResetTexture(this->PreTauTexture, renWin, vtkTextureObject::Linear);
      ResetTexture(this->PreColorTexture, renWin, vtkTextureObject::Linear);
      const std::vector<float>& tau = *described.MeanTauTable;
      const std::vector<float>& ratio = *described.ColorPerOpacityTable;
      this->PreTauTexture->Create2DFromRaw(n, n, 1, VTK_FLOAT, const_cast<float*>(tau.data()));
      // T C / alpha: its trilinear filter is the tau-weighted interpolation
      // sum_c w_c T_c (C / alpha)_c of vtkPiecewisePreIntegrator::LookUp.
      std::vector<float> weighted(ratio.size());
      for (size_t e = 0; e < tau.size(); ++e)
      {
        for (size_t q = 3 * e * nk; q < 3 * (e + 1) * nk; ++q)
        {
          weighted[q] = tau[e] * ratio[q];
        }
      }
      this->PreColorTexture->Create3DFromRaw(nk, n, n, 3, VTK_FLOAT, weighted.data());
    }
    const double* srange = described.TableScalarRange;
    this->PreAxes[0] = static_cast<float>(srange[0]);
    this->PreAxes[1] = static_cast<float>(srange[1]);
    this->PreAxes[2] = static_cast<float>((n - 1) / (srange[1] - srange[0]));
    this->PreAxes[3] = static_cast<float>(n);
    this->PreLengths[0] = static_cast<float>(described.TableLogMinimumLength);
    this->PreLengths[1] = static_cast<float>(described.TableLogLengthScale);
    this->PreLengths[2] = static_cast<float>(nk);
    this->PreLengths[3] = static_cast<float>(described.TableMaximumLength);
    this->FramePreTau = this->PreTauTexture;
    this->FramePreColor = this->PreColorTexture;
  }
}

//------------------------------------------------------------------------------
int vtkPiecewiseProjectedTetrahedraGPU::CaptureSceneDepth(
  vtkOpenGLRenderWindow* renWin, const View& view)
{
  const int x = view.Origin[0], y = view.Origin[1], w = view.Size[0], h = view.Size[1];
  vtkOpenGLState* ostate = renWin->GetState();
  vtkTextureObject* depth = this->SceneDepth;
  depth->SetContext(renWin);
  vtkOpenGLClearErrorMacro();
  // The source: the renderer's framebuffer, still bound for reading.
  GLint readFramebuffer = 0, samples = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  glGetIntegerv(GL_SAMPLES, &samples);
  int format[3] = { 24, 0, 0 };
  if (readFramebuffer != 0)
  {
    GLint type = GL_NONE, bits = 0, stencil = 0;
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE)
    {
      return 0; // no depth attachment: nothing to honour
    }
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
      GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
    format[0] = bits;
    format[1] = type == GL_FLOAT ? 1 : 0;
    format[2] = stencil;
  }
  const bool sizeChanged = static_cast<int>(depth->GetWidth()) != w ||
    static_cast<int>(depth->GetHeight()) != h || !depth->GetHandle();
  const bool formatChanged = !std::equal(format, format + 3, this->SceneDepthFormat);
  if (sizeChanged || formatChanged)
  {
    ResetTexture(depth, renWin, vtkTextureObject::Nearest);
    if (samples == 0)
    {
      // Copied below: any depth format converts.
      depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    }
    else if (format[2] > 0)
    {
      depth->AllocateDepthStencil(w, h); // a blit needs the source's format
    }
    else
    {
      depth->AllocateDepth(w, h,
        format[1] ? vtkTextureObject::Float32
                  : (format[0] <= 16 ? vtkTextureObject::Fixed16
                                     : (format[0] <= 24 ? vtkTextureObject::Fixed24
                                                        : vtkTextureObject::Fixed32)));
    }
    std::copy(format, format + 3, this->SceneDepthFormat);
    this->SceneDepthFBO->ReleaseGraphicsResources(renWin);
  }
  if (samples == 0)
  {
    depth->CopyFromFrameBuffer(x, y, 0, 0, w, h);
  }
  else
  {
    // Resolve by a blit (one sample per pixel) into our depth texture.
    vtkTextureObject* color = this->SceneDepthColor;
    color->SetContext(renWin);
    if (static_cast<int>(color->GetWidth()) != w || static_cast<int>(color->GetHeight()) != h ||
      !color->GetHandle())
    {
      color->ReleaseGraphicsResources(renWin);
      color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    }
    this->SceneDepthFBO->SetContext(renWin);
    ostate->PushDrawFramebufferBinding();
    this->SceneDepthFBO->Bind(GL_DRAW_FRAMEBUFFER);
    this->SceneDepthFBO->AddColorAttachment(0, color);
    this->SceneDepthFBO->AddDepthAttachment(depth);
    const bool complete =
      this->SceneDepthFBO->CheckFrameBufferStatus(GL_DRAW_FRAMEBUFFER) != 0;
    if (complete)
    {
      ostate->vtkglBlitFramebuffer(
        x, y, x + w, y + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    }
    ostate->PopDrawFramebufferBinding();
    if (!complete)
    {
      return -1;
    }
  }
  return glGetError() == GL_NO_ERROR ? 1 : -1;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPiecewiseProjectedTetrahedraGPU::ReadyProgram(
  vtkOpenGLRenderWindow* renWin, const Variant& variant, int vertexFloats)
{
  const int kernel = variant.Kernel;
  const bool parallel = variant.Parallel, nearClip = variant.NearClip;
  const bool lengthScale = variant.LengthScale, sceneDepth = variant.SceneDepth;
  const bool directColor = variant.DirectColor, twoFields = variant.TwoFields;
  const bool stepColors = variant.StepColors, walkModel = variant.WalkModel;
  static const char* defines[] = { "", "#define KERNEL_HOMOGENEOUS\n", "#define KERNEL_LINEAR\n",
    "#define KERNEL_PSI_TABLE\n", "#define KERNEL_PRE_INTEGRATION\n" };
  std::string fs = Shaders::FragmentShader;
  const std::string header = std::string("//VTK::System::Dec\n") + defines[kernel] +
    "#define ERFCX_TERMS " + std::to_string(Shaders::ErfcxTerms) + "\n" +
    "#define DAWSON_TERMS " + std::to_string(Shaders::DawsonTerms) + "\n" +
    "#define CHEBYSHEV_SCALE " + std::to_string(Shaders::ChebyshevScale) + "\n" +
    "#define SERIES_MAXIMUM " + std::to_string(Shaders::SeriesMaximum) + "\n" +
    "#define SERIES_TERMS " + std::to_string(Shaders::SeriesTerms) + "\n" +
    (nearClip ? "#define NEAR_CLIP\n" : "") + (lengthScale ? "#define LENGTH_SCALE\n" : "") +
    (parallel ? "#define PARALLEL\n" : "") + (sceneDepth ? "#define SCENE_DEPTH\n" : "") +
    (directColor ? "#define DIRECT_COLOR\n" : "") + (twoFields ? "#define TWO_FIELDS\n" : "") +
    (stepColors ? "#define STEP_COLORS\n" : "") + (walkModel ? "#define WALK_MODEL\n" : "");
  vtkShaderProgram::Substitute(fs, "//VTK::System::Dec\n", header, false);
  std::string vs = Shaders::VertexShader;
  vtkShaderProgram::Substitute(vs, "//VTK::System::Dec\n",
    std::string("//VTK::System::Dec\n") + (parallel ? "#define PARALLEL\n" : "") +
      (directColor ? "#define DIRECT_COLOR\n" : "") + (twoFields ? "#define TWO_FIELDS\n" : ""),
    false);
  vtkShaderProgram* program =
    renWin->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (program && program != this->VAOProgram)
  {
    this->BindAttributes(program, directColor, twoFields, vertexFloats);
  }
  return program;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::BindAttributes(
  vtkShaderProgram* program, bool directColor, bool twoFields, int vertexFloats)
{
  this->VAO->ShaderProgramChanged();
  this->VAO->Bind();
  this->VBO->Bind();
  // The vertex record in vec4s (vtkPiecewiseSlabGeometry); the colours
  // exist for dependent components only, the colour scalar and its bounds
  // for two.
  const char* attributes[] = { "vertexMC", "cellCenterIn", "cellPlane0", "cellPlane1",
    "cellPlane2", "cellPlane3", "cellFieldIn", "cellColorRIn", "cellColorGIn", "cellColorBIn",
    "cellValueIn", "cellSlopeIn", "cellIntervalIn", "cellField0In", "cellBounds0In" };
  constexpr int CellVec4s = vtkPiecewiseSlabGeometry::CellVec4s;
  constexpr int ColorVec4s = vtkPiecewiseSlabGeometry::ColorVec4s;
  int vec4 = 0;
  for (int a = 0; a < 15; ++a)
  {
    const bool color = a >= 1 + CellVec4s && a < 1 + CellVec4s + ColorVec4s;
    const bool field0 = a >= 13;
    if ((color && !directColor) || (field0 && !twoFields))
    {
      continue; // not in the record
    }
    // The kernels read different ones.
    if (program->IsAttributeUsed(attributes[a]))
    {
      this->VAO->AddAttributeArray(program, this->VBO, attributes[a],
        4 * vec4 * static_cast<int>(sizeof(float)), vertexFloats * sizeof(float), VTK_FLOAT,
        a == 0 ? 3 : 4, false);
    }
    ++vec4;
  }
  this->VAO->Release();
  this->VAOProgram = program;
}


//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::Draw(
  vtkOpenGLRenderWindow* renWin, const View& view, const Frame& frame)
{
  vtkOpenGLState* ostate = renWin->GetState();
  // The float framebuffer, the renderer's size.
  const int width = view.Size[0], height = view.Size[1];
  if (this->FBOSize[0] != width || this->FBOSize[1] != height)
  {
    ostate->PushFramebufferBindings();
    this->FBO->SetContext(renWin);
    if (this->FBOSize[0] == 0)
    {
      this->FBO->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0);
    }
    else
    {
      this->FBO->Bind();
      this->FBO->Resize(width, height);
    }
    ostate->PopFramebufferBindings();
    this->FBOSize[0] = width;
    this->FBOSize[1] = height;
  }

  {
    ostate->PushFramebufferBindings();
    this->FBO->Bind();
    this->FBO->ActivateDrawBuffer(0);
    vtkOpenGLState::ScopedglViewport viewport(ostate);
    vtkOpenGLState::ScopedglScissor scissor(ostate);
    vtkOpenGLState::ScopedglClearColor clearColor(ostate);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cull(ostate, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(ostate, GL_SCISSOR_TEST);
    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglScissor(0, 0, width, height);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglEnable(GL_BLEND);
    // Premultiplied *over*, back to front, for colour and alpha alike.
    ostate->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    // Keep the faces facing away from the eye (outward windings).
    ostate->vtkglEnable(GL_CULL_FACE);
    ostate->vtkglCullFace(view.Mirrored ? GL_BACK : GL_FRONT);

    vtkShaderProgram* program = frame.Program;
    program->SetUniformMatrix4x4("MCDCMatrix", const_cast<float*>(view.DeviceMatrix));
    const float eye[3] = { static_cast<float>(view.Eye[0]), static_cast<float>(view.Eye[1]),
      static_cast<float>(view.Eye[2]) };
    const float dir[3] = { static_cast<float>(view.Direction[0]),
      static_cast<float>(view.Direction[1]), static_cast<float>(view.Direction[2]) };
    program->SetUniform3f("eyeLocal", eye);
    program->SetUniform3f("directionLocal", dir);
    program->SetUniform4f("nearPlaneLocal", view.NearPlane);
    if (view.LengthScale > 0.0f)
    {
      program->SetUniformf("lengthScale", view.LengthScale);
    }
    else
    {
      program->SetUniformMatrix3x3("lengthMatrix", const_cast<float*>(view.LengthMatrix));
    }
    // The model's constant values below and above its breakpoints (the
    // pre-integration kernel's pieces outside the table).
    program->SetUniform4f("preBelow", frame.Below);
    program->SetUniform4f("preAbove", frame.Above);
    const vtkPiecewiseLinearKernelFits::Coefficients& fits =
      vtkPiecewiseLinearKernelFits::GetCoefficients();
    program->SetUniform1fv("erfcxCoefficients", Shaders::DawsonTerms, fits.Erfcx);
    program->SetUniform1fv("dawsonLow", Shaders::DawsonTerms, fits.DawsonLow);
    program->SetUniform1fv("dawsonHigh", Shaders::DawsonTerms, fits.DawsonHigh);
    // Texel centres at the table's ends: coordinate (x (N - 1) + 0.5) / N.
    const float* psiSize = this->PsiSize;
    const float psiMap[4] = { (psiSize[0] - 1.0f) / psiSize[0], (psiSize[1] - 1.0f) / psiSize[1],
      0.5f / psiSize[0], 0.5f / psiSize[1] };
    program->SetUniform4f("psiTableMap", psiMap);
    program->SetUniform4f("preAxes", this->PreAxes);
    program->SetUniform4f("preLengths", this->PreLengths);

    std::vector<std::pair<const char*, vtkTextureObject*>> textures;
    if (frame.StepColors)
    {
      const std::vector<float>& stepColors = *frame.StepColors;
      const double* stepRange = frame.StepRange;
      const int n = static_cast<int>(stepColors.size() / 3);
      if (stepColors != this->UploadedStepColors)
      {
        vtkTextureObject* t = this->StepTexture;
        ResetTexture(t, renWin, vtkTextureObject::Nearest);
        t->Create2DFromRaw(n, 1, 3, VTK_FLOAT, const_cast<float*>(stepColors.data()));
        this->UploadedStepColors = stepColors;
      }
      const float axis[3] = { static_cast<float>(stepRange[0]),
        static_cast<float>(n / (stepRange[1] - stepRange[0])), static_cast<float>(n) };
      program->SetUniform3f("stepAxis", axis);
      textures.emplace_back("stepColors", this->StepTexture.Get());
    }
    if (frame.ModelIntervals)
    {
      const std::vector<float>& intervals = *frame.ModelIntervals;
      if (intervals != this->UploadedModelIntervals)
      {
        vtkTextureObject* t = this->ModelTexture;
        ResetTexture(t, renWin, vtkTextureObject::Nearest);
        t->Create2DFromRaw(static_cast<unsigned int>(intervals.size() / 12), 3, 4, VTK_FLOAT,
          const_cast<float*>(intervals.data()));
        this->UploadedModelIntervals = intervals;
      }
      textures.emplace_back("modelIntervals", this->ModelTexture.Get());
    }
    if (this->FramePsiTexture)
    {
      textures.emplace_back("psiTable", this->FramePsiTexture);
    }
    if (this->FramePreTau)
    {
      textures.emplace_back("preMeanTau", this->FramePreTau);
      textures.emplace_back("preColor", this->FramePreColor);
    }
    if (frame.SceneDepth)
    {
      textures.emplace_back("sceneDepth", this->SceneDepth.Get());
    }
    for (auto& t : textures)
    {
      t.second->Activate();
      program->SetUniformi(t.first, t.second->GetTextureUnit());
    }

    this->VAO->Bind();
    this->IBO->Bind();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(frame.IndexCount), GL_UNSIGNED_INT, nullptr);
    this->IBO->Release();
    this->VAO->Release();
    for (auto& t : textures)
    {
      t.second->Deactivate();
    }
    ostate->vtkglCullFace(GL_BACK);

    this->ImageWindow = renWin;
    this->ImageStale = true;
    ostate->PopFramebufferBindings();
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::ReadImage()
{
  vtkOpenGLRenderWindow* renWin = this->ImageWindow;
  if (this->ImageStale && renWin)
  {
    // Read the float framebuffer of the last render.
    renWin->MakeCurrent();
    vtkOpenGLState* ostate = renWin->GetState();
    const int width = this->FBOSize[0], height = this->FBOSize[1];
    vtkImageData* image = this->Image;
    image->SetDimensions(width, height, 1);
    image->SetSpacing(1.0, 1.0, 1.0);
    image->SetOrigin(0.0, 0.0, 0.0);
    vtkNew<vtkFloatArray> rgba;
    rgba->SetName("RGBA");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
    ostate->PushFramebufferBindings();
    this->FBO->Bind();
    this->FBO->ActivateReadBuffer(0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
    ostate->PopFramebufferBindings();
    image->GetPointData()->SetScalars(rgba);
    image->Modified();
  }
  this->ImageStale = false;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::ClearImage()
{
  this->ImageStale = false;
  this->Image->Initialize();
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::Composite(vtkOpenGLRenderWindow* renWin)
{
  // The float image onto the window: premultiplied *over*.
  vtkOpenGLState* ostate = renWin->GetState();
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, Shaders::CompositeShader, nullptr));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* quad = this->Quad->Program;
  if (quad)
  {
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    vtkTextureObject* color = this->FBO->GetColorAttachmentAsTextureObject(0);
    color->Activate();
    quad->SetUniformi("image", color->GetTextureUnit());
    this->Quad->Render();
    color->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraGPU::ReleaseGraphicsResources(vtkWindow* window)
{
  this->VBO->ReleaseGraphicsResources();
  this->SlabsUploaded = false;
  this->IBO->ReleaseGraphicsResources();
  this->VAO->ReleaseGraphicsResources();
  this->VAOProgram = nullptr;
  for (vtkTextureObject* t :
    { this->PsiTexture.Get(), this->PreTauTexture.Get(), this->PreColorTexture.Get(),
      this->SceneDepth.Get(), this->SceneDepthColor.Get(), this->StepTexture.Get(),
      this->ModelTexture.Get() })
  {
    t->ReleaseGraphicsResources(window);
  }
  this->PsiTable.reset();
  this->UploadedStepColors.clear();
  this->UploadedModelIntervals.clear();
  this->PreIntegrator = nullptr;
  this->PreKey = 0;
  this->FBO->ReleaseGraphicsResources(window);
  this->SceneDepthFBO->ReleaseGraphicsResources(window);
  this->SceneDepthFormat[0] = -1;
  this->ImageStale = false; // its framebuffer is gone
  this->FBOSize[0] = this->FBOSize[1] = 0;
  this->Quad.reset();
}
