#include "vtkConfocalImageDisplay.h"

#include "vtkNew.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <string>

struct vtkConfocalImageDisplay::Resources
{
  vtkNew<vtkTextureObject> Texture;
  vtkOpenGLHelper Program;
  bool Compiled = false;
};

vtkConfocalImageDisplay::vtkConfocalImageDisplay()
  : GL(new Resources)
{
}

vtkConfocalImageDisplay::~vtkConfocalImageDisplay() = default;

void vtkConfocalImageDisplay::Draw(vtkRenderer* renderer, const int viewportSize[2],
  const int origin[2], const int size[2], float depth, bool interpolate, const unsigned char* rgba)
{
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window || size[0] < 1 || size[1] < 1)
  {
    return;
  }
  vtkOpenGLClearErrorMacro();
  Resources& gl = *this->GL;
  gl.Texture->SetContext(window);
  const int filter = interpolate ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  gl.Texture->SetMinificationFilter(filter);
  gl.Texture->SetMagnificationFilter(filter);
  gl.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  gl.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  gl.Texture->Create2DFromRaw(static_cast<unsigned int>(size[0]),
    static_cast<unsigned int>(size[1]), 4, VTK_UNSIGNED_CHAR,
    const_cast<void*>(static_cast<const void*>(rgba)));

  // The quad's corners are the image's pixel edges in the viewport's NDC; texture coordinates
  // 0 and 1 are the texture's edges, so pixel centres meet texel centres.
  const float d = 2.0f * depth - 1.0f;
  const float x0 =
    2.0f * static_cast<float>(origin[0]) / static_cast<float>(viewportSize[0]) - 1.0f;
  const float x1 =
    2.0f * static_cast<float>(origin[0] + size[0]) / static_cast<float>(viewportSize[0]) - 1.0f;
  const float y0 =
    2.0f * static_cast<float>(origin[1]) / static_cast<float>(viewportSize[1]) - 1.0f;
  const float y1 =
    2.0f * static_cast<float>(origin[1] + size[1]) / static_cast<float>(viewportSize[1]) - 1.0f;
  float verts[12] = { x0, y0, d, x1, y0, d, x1, y1, d, x0, y1, d };
  float tcoords[8] = { 0.0f, 0.0f, 1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f };

  if (!gl.Compiled || !gl.Program.Program)
  {
    // A pass-through vertex shader (VTK's vtkTextureObjectVS, which is not installed).
    const std::string vertex = "//VTK::System::Dec\n"
                               "in vec4 vertexMC;\n"
                               "in vec2 tcoordMC;\n"
                               "out vec2 tcoordVC;\n"
                               "void main()\n"
                               "{\n"
                               "  tcoordVC = tcoordMC;\n"
                               "  gl_Position = vertexMC;\n"
                               "}\n";
    const std::string fragment = "//VTK::System::Dec\n"
                                 "//VTK::Output::Dec\n"
                                 "in vec2 tcoordVC;\n"
                                 "uniform sampler2D source;\n"
                                 "void main(void)\n"
                                 "{\n"
                                 "  gl_FragData[0] = texture2D(source, tcoordVC);\n"
                                 "}\n";
    vtkShaderProgram* program =
      window->GetShaderCache()->ReadyShaderProgram(vertex.c_str(), fragment.c_str(), "");
    if (program != gl.Program.Program)
    {
      gl.Program.Program = program;
      gl.Program.VAO->ShaderProgramChanged();
    }
    gl.Program.ShaderSourceTime.Modified();
    gl.Compiled = true;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(gl.Program.Program);
  }
  if (!gl.Program.Program)
  {
    return;
  }

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglDepthMask(GL_FALSE); // depth tested, not written
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied "over"
  gl.Texture->Activate();
  gl.Program.Program->SetUniformi("source", gl.Texture->GetTextureUnit());
  vtkOpenGLRenderUtilities::RenderQuad(verts, tcoords, gl.Program.Program, gl.Program.VAO);
  gl.Texture->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after drawing the ray-cast image");
}

void vtkConfocalImageDisplay::ReleaseGraphicsResources(vtkWindow* window)
{
  this->GL->Texture->ReleaseGraphicsResources(window);
  this->GL->Program.ReleaseGraphicsResources(window);
  this->GL->Compiled = false;
}
