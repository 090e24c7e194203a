#include "vtkScanlineImageDrawer.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkScanlineCompat.h" // VTK's OpenGL header
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

vtkStandardNewMacro(vtkScanlineImageDrawer);

namespace
{
const char* const kFragmentShader = "//VTK::System::Dec\n"
                                    "in vec2 texCoord;\n"
                                    "uniform sampler2D image;\n"
                                    "//VTK::Output::Dec\n"
                                    "void main()\n"
                                    "{\n"
                                    "  gl_FragData[0] = texture(image, texCoord);\n"
                                    "}\n";
const char* const kDepthFragmentShader = "//VTK::System::Dec\n"
                                         "in vec2 texCoord;\n"
                                         "uniform sampler2D image;\n"
                                         "//VTK::Output::Dec\n"
                                         "void main()\n"
                                         "{\n"
                                         "  vec4 c = texture(image, texCoord);\n"
                                         "  if (c == vec4(0.0))\n"
                                         "    discard;\n"
                                         "  gl_FragData[0] = c;\n"
                                         "  gl_FragDepth = 0.0;\n"
                                         "}\n";
} // namespace

vtkScanlineImageDrawer::vtkScanlineImageDrawer() = default;

vtkScanlineImageDrawer::~vtkScanlineImageDrawer() = default;

bool vtkScanlineImageDrawer::Draw(
  vtkRenderer* ren, int width, int height, const float* rgba, bool writeDepth)
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win || width <= 0 || height <= 0)
    return false;
  vtkOpenGLState* state = win->GetState();
  this->Texture->SetContext(win);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!this->Texture->Create2DFromRaw(width, height, 4, VTK_FLOAT, const_cast<float*>(rgba)))
    return false;
  std::unique_ptr<vtkOpenGLQuadHelper>& quad = writeDepth ? this->DepthQuad : this->Quad;
  if (!quad)
    quad.reset(new vtkOpenGLQuadHelper(
      win, nullptr, writeDepth ? kDepthFragmentShader : kFragmentShader, nullptr));
  else
    win->GetShaderCache()->ReadyShaderProgram(quad->Program);
  if (!quad->Program)
    return false;

  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  if (writeDepth)
  {
    // Depth writes need the test on; ALWAYS passes every fragment.
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_ALWAYS);
    state->vtkglDepthMask(GL_TRUE);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_FALSE);
  }
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  this->Texture->Activate();
  quad->Program->SetUniformi("image", this->Texture->GetTextureUnit());
  quad->Render();
  this->Texture->Deactivate();
  return true;
}

void vtkScanlineImageDrawer::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Texture->ReleaseGraphicsResources(win);
  for (std::unique_ptr<vtkOpenGLQuadHelper>* q : { &this->Quad, &this->DepthQuad })
  {
    if (*q)
      (*q)->ReleaseGraphicsResources(win);
    q->reset();
  }
}
