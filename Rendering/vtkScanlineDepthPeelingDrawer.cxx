#include "vtkScanlineDepthPeelingDrawer.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkScanlineCompat.h" // VTK's OpenGL header
#include "vtkScanlineFrameSettings.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"

#include "slv/DepthProfile.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkScanlineDepthPeelingDrawer);

namespace
{
// The pass replaces DepthPeeling::Dec and CallWorker::Impl; the latter
// calls initializeRayCast() and castRay(start, end) with window depths and
// reads g_opacityThreshold (VTK's ray caster names, kept). castRay mirrors
// slv::DepthProfile::segment.
const char* const kShader = R"(//VTK::System::Dec
in vec2 texCoord;
uniform samplerBuffer knotDepths;
uniform samplerBuffer knotColours;
uniform samplerBuffer pixelKnots;
uniform ivec2 imageSize;
uniform vec2 in_inverseWindowSize;
// z_ndc = a + b / z_e (perspective, p = 0) or a + b z_e (parallel, p = 1).
uniform vec3 depthMap;
const float g_opacityThreshold = 1.0 - 1.0 / 255.0;
//VTK::DepthPeeling::Dec
//VTK::Output::Dec

int g_first = 0;
int g_count = 0;

void initializeRayCast()
{
  ivec2 ij = clamp(ivec2(texCoord * vec2(imageSize)), ivec2(0), imageSize - ivec2(1));
  vec4 p = texelFetch(pixelKnots, ij.y * imageSize.x + ij.x);
  g_first = int(p.x) * 4096 + int(p.y);
  g_count = int(p.z);
}

// Knots are in view depth, where tau is linear through a homogeneous cell;
// window depth is not (in perspective).
float viewDepth(float windowDepth)
{
  float ndc = 2.0 * windowDepth - 1.0;
  return depthMap.z > 0.5 ? (ndc - depthMap.x) / depthMap.y : depthMap.y / (ndc - depthMap.x);
}

// Premultiplied colour and tau of the volume in front of view depth z.
vec4 profileAt(float z)
{
  if (g_count == 0 || z < texelFetch(knotDepths, g_first).r)
    return vec4(0.0);
  int i = g_count - 1;
  while (i > 0 && texelFetch(knotDepths, g_first + i).r > z)
    --i;
  vec4 v = texelFetch(knotColours, g_first + i);
  if (i + 1 < g_count)
  {
    float da = texelFetch(knotDepths, g_first + i).r;
    float db = texelFetch(knotDepths, g_first + i + 1).r;
    v = mix(v, texelFetch(knotColours, g_first + i + 1), (z - da) / (db - da));
  }
  return vec4(v.rgb * (1.0 - exp(-v.a)), v.a);
}

// The volume between window depths zStart and zEnd, composited alone.
vec4 castRay(float zStart, float zEnd)
{
  if (!(zStart < zEnd))
    return vec4(0.0);
  vec4 a = profileAt(viewDepth(zStart));
  vec4 b = profileAt(viewDepth(zEnd));
  float Ta = exp(-a.a);
  if (!(Ta > 0.0))
    return vec4(0.0);
  float alpha = max(0.0, 1.0 - exp(-(b.a - a.a)));
  return vec4(clamp((b.rgb - a.rgb) / Ta, vec3(0.0), vec3(alpha)), alpha);
}

void main()
{
  // Like the ray caster's bounding box: pixels without volume write
  // nothing, so that the pass's occlusion queries count only the volume's.
  initializeRayCast();
  if (g_count == 0)
    discard;
  //VTK::CallWorker::Impl
}
)";

/// The dual depth peeling pass among those drawing the volume now.
vtkOpenGLRenderPass* peelingPass(vtkVolume* volume)
{
  vtkInformation* info = volume ? volume->GetPropertyKeys() : nullptr;
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
    return nullptr;
  for (int i = 0; i < info->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
  {
    vtkObjectBase* p = info->Get(vtkOpenGLRenderPass::RenderPasses(), i);
    if (p && p->IsA("vtkDualDepthPeelingPass"))
      return static_cast<vtkOpenGLRenderPass*>(p);
  }
  return nullptr;
}
} // namespace

vtkScanlineDepthPeelingDrawer::vtkScanlineDepthPeelingDrawer() = default;

vtkScanlineDepthPeelingDrawer::~vtkScanlineDepthPeelingDrawer() = default;

vtkScanlineDepthPeelingDrawer::Stage vtkScanlineDepthPeelingDrawer::Prepare(
  vtkVolume* volume, vtkAbstractVolumeMapper* mapper)
{
  this->Pass = peelingPass(volume);
  this->Prepared = NotPeeling;
  if (!this->Pass)
    return NotPeeling;
  std::string vs, gs, fs = kShader;
  this->Pass->PreReplaceShaderValues(vs, gs, fs, mapper, volume);
  this->Pass->PostReplaceShaderValues(vs, gs, fs, mapper, volume);
  // The pass has no getter for its stage: each stage's code samples its
  // own textures.
  if (fs.find("lastFrontColorTex") != std::string::npos)
    this->Prepared = Peel;
  else if (fs.find("depthRangeTex") != std::string::npos)
    this->Prepared = RemainderBlend;
  else if (fs.find("innerDepthTex") != std::string::npos)
    this->Prepared = OutsideRange;
  if (this->Prepared == NotPeeling)
    this->Pass = nullptr;
  else
    this->FragmentShader = fs;
  return this->Prepared;
}

bool vtkScanlineDepthPeelingDrawer::Upload(
  vtkRenderer* ren, const slv::DepthProfile& profile, std::string& error)
{
  this->Uploaded = false;
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkScanlineFrameSettings::WindowDepthMap map;
  if (!win)
  {
    error = "the render window is not an OpenGL window";
    return false;
  }
  if (!vtkScanlineFrameSettings::WindowDepths(ren, map))
  {
    error = "the camera maps no depth range";
    return false;
  }
  const std::size_t pixels = static_cast<std::size_t>(profile.width) * profile.height;
  if (profile.offsets.size() != pixels + 1 || pixels == 0)
  {
    error = "no depth profile was rendered";
    return false;
  }
  int maxTexels = 0;
  win->GetState()->vtkglGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  const std::size_t knots = std::max<std::size_t>(profile.knots.size(), 1);
  if (maxTexels > 0 && std::max(knots, pixels) > static_cast<std::size_t>(maxTexels))
  {
    error = "the depth profile's " + std::to_string(profile.knots.size()) + " knots over " +
            std::to_string(pixels) + " pixels exceed this OpenGL's texture buffer size (" +
            std::to_string(maxTexels) + ")";
    return false;
  }
  // Empty buffers are not allowed: one zero knot stands for none.
  std::vector<float> depths(knots, 0.0f), colours(4 * knots, 0.0f), perPixel(4 * pixels);
  for (std::size_t k = 0; k < profile.knots.size(); ++k)
  {
    const slv::ProfileKnot& n = profile.knots[k];
    depths[k] = n.depth;
    colours[4 * k + 0] = n.r;
    colours[4 * k + 1] = n.g;
    colours[4 * k + 2] = n.b;
    colours[4 * k + 3] = n.tau;
  }
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const std::uint32_t first = profile.offsets[p];
    perPixel[4 * p + 0] = static_cast<float>(first / 4096);
    perPixel[4 * p + 1] = static_cast<float>(first % 4096);
    perPixel[4 * p + 2] = static_cast<float>(profile.offsets[p + 1] - first);
    perPixel[4 * p + 3] = 0.0f;
  }
  const auto upload = [&](vtkOpenGLBufferObject* bo, vtkTextureObject* tex,
                        const std::vector<float>& values, int comps)
  {
    tex->SetContext(win);
    return bo->Upload(values, vtkOpenGLBufferObject::TextureBuffer) &&
           tex->CreateTextureBuffer(
             static_cast<unsigned int>(values.size() / comps), comps, VTK_FLOAT, bo);
  };
  if (!upload(this->DepthBuffer, this->Depths, depths, 1) ||
      !upload(this->ColourBuffer, this->Colours, colours, 4) ||
      !upload(this->PixelBuffer, this->Pixels, perPixel, 4))
  {
    error = "the depth profile's texture buffers could not be made";
    return false;
  }
  this->DepthMap[0] = static_cast<float>(map.a);
  this->DepthMap[1] = static_cast<float>(map.b);
  this->DepthMap[2] = map.parallel ? 1.0f : 0.0f;
  this->ImageSize[0] = profile.width;
  this->ImageSize[1] = profile.height;
  this->Uploaded = true;
  return true;
}

bool vtkScanlineDepthPeelingDrawer::Draw(
  vtkRenderer* ren, vtkVolume* volume, vtkAbstractVolumeMapper* mapper, std::string& error)
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win || !this->Pass || !this->Uploaded)
  {
    error = "nothing to draw in this depth peeling stage";
    return false;
  }
  std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Quads[this->FragmentShader];
  if (!quad)
    quad.reset(new vtkOpenGLQuadHelper(win, nullptr, this->FragmentShader.c_str(), nullptr));
  else
    win->GetShaderCache()->ReadyShaderProgram(quad->Program);
  if (!quad->Program)
  {
    error = "the depth peeling shader did not build";
    return false;
  }
  // The pass set the blending and draw buffers of its stage; the quad must
  // only pass the depth test and face culling.
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);

  int vw = 0, vh = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &x0, &y0);
  this->Depths->Activate();
  this->Colours->Activate();
  this->Pixels->Activate();
  vtkShaderProgram* program = quad->Program;
  program->SetUniformi("knotDepths", this->Depths->GetTextureUnit());
  program->SetUniformi("knotColours", this->Colours->GetTextureUnit());
  program->SetUniformi("pixelKnots", this->Pixels->GetTextureUnit());
  program->SetUniform2i("imageSize", this->ImageSize);
  const float inverse[2] = { 1.0f / std::max(vw, 1), 1.0f / std::max(vh, 1) };
  program->SetUniform2f("in_inverseWindowSize", inverse);
  program->SetUniform3f("depthMap", this->DepthMap);
  this->Pass->SetShaderParameters(program, mapper, volume, quad->VAO);
  quad->Render();
  this->Depths->Deactivate();
  this->Colours->Deactivate();
  this->Pixels->Deactivate();
  return true;
}

void vtkScanlineDepthPeelingDrawer::ReleaseGraphicsResources(vtkWindow* win)
{
  for (vtkTextureObject* t : { this->Depths.Get(), this->Colours.Get(), this->Pixels.Get() })
    t->ReleaseGraphicsResources(win);
  for (vtkOpenGLBufferObject* b :
    { this->DepthBuffer.Get(), this->ColourBuffer.Get(), this->PixelBuffer.Get() })
    b->ReleaseGraphicsResources();
  for (auto& q : this->Quads)
    if (q.second)
      q.second->ReleaseGraphicsResources(win);
  this->Quads.clear();
  this->Uploaded = false;
}

void vtkScanlineDepthPeelingDrawer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stage: " << this->Prepared << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Uploaded: " << this->Uploaded << "\n";
}
