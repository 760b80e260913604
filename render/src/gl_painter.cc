#include "gl_painter.h"

#include <algorithm>
#include <cstddef>
#include <string>

namespace rotorwake::render::internal {
namespace {

constexpr char kVertexShader[] = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // x_px, y_px (origin top-left, y down), depth
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_size_px;
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = vec4(2.0 * a_position.x / u_size_px.x - 1.0,
                     1.0 - 2.0 * a_position.y / u_size_px.y, a_position.z, 1.0);
  v_uv = a_uv;
  v_color = a_color;
}
)";

constexpr char kFragmentShader[] = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
  frag_color = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r);
}
)";

}  // namespace

Status GlPainter::Create(GlContext* context, int width_px, int height_px, int samples,
                         int atlas_size_px, std::unique_ptr<GlPainter>* painter) {
  std::unique_ptr<GlPainter> result(new GlPainter());
  result->context_ = context;
  result->width_px_ = width_px;
  result->height_px_ = height_px;
  result->samples_ = samples;
  if (Status status = result->Init(atlas_size_px); !status.ok()) return status;
  *painter = std::move(result);
  return Status::Ok();
}

Status GlPainter::Init(int atlas_size_px) {
  const GlFunctions& gl = context_->gl();
  atlas_size_px_ = atlas_size_px;
  GLint max_samples = 0;
  gl.glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples_, 0, std::max(max_samples, 0));

  // Multisampled colour + depth, resolved by a blit into a single-sample colour buffer.
  gl.glGenFramebuffers(1, &msaa_fbo_);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl.glGenRenderbuffers(1, &msaa_color_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_px_, height_px_);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  gl.glGenRenderbuffers(1, &msaa_depth_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_px_,
                                      height_px_);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Error("multisampled framebuffer incomplete (" + std::to_string(samples_) +
                         " samples)");
  }
  gl.glGenFramebuffers(1, &resolve_fbo_);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl.glGenRenderbuffers(1, &resolve_color_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width_px_, height_px_);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_color_);
  if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Error("resolve framebuffer incomplete");
  }

  const auto compile = [&gl](GLenum type, const char* source, GLuint* shader) {
    *shader = gl.glCreateShader(type);
    gl.glShaderSource(*shader, 1, &source, nullptr);
    gl.glCompileShader(*shader);
    GLint ok = 0;
    gl.glGetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return std::string();
    char log[1024] = {};
    gl.glGetShaderInfoLog(*shader, sizeof(log), nullptr, log);
    return std::string(log);
  };
  GLuint vertex = 0;
  GLuint fragment = 0;
  if (std::string log = compile(GL_VERTEX_SHADER, kVertexShader, &vertex); !log.empty()) {
    return Status::Error("vertex shader: " + log);
  }
  if (std::string log = compile(GL_FRAGMENT_SHADER, kFragmentShader, &fragment); !log.empty()) {
    return Status::Error("fragment shader: " + log);
  }
  program_ = gl.glCreateProgram();
  gl.glAttachShader(program_, vertex);
  gl.glAttachShader(program_, fragment);
  gl.glLinkProgram(program_);
  gl.glDeleteShader(vertex);
  gl.glDeleteShader(fragment);
  GLint linked = 0;
  gl.glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    char log[1024] = {};
    gl.glGetProgramInfoLog(program_, sizeof(log), nullptr, log);
    return Status::Error(std::string("shader link: ") + log);
  }
  size_uniform_ = gl.glGetUniformLocation(program_, "u_size_px");
  gl.glUseProgram(program_);
  gl.glUniform1i(gl.glGetUniformLocation(program_, "u_atlas"), 0);

  gl.glGenVertexArrays(1, &vao_);
  gl.glBindVertexArray(vao_);
  gl.glGenBuffers(1, &vbo_);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto attribute = [&gl](GLuint index, GLint size, std::size_t offset) {
    gl.glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                             reinterpret_cast<const void*>(offset));
    gl.glEnableVertexAttribArray(index);
  };
  attribute(0, 3, offsetof(Vertex, x_px));
  attribute(1, 2, offsetof(Vertex, u));
  attribute(2, 4, offsetof(Vertex, r));

  gl.glGenTextures(1, &texture_);
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, texture_);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
    return Status::Error("GL error " + std::to_string(error) + " while setting up");
  }
  return Status::Ok();
}

GlPainter::~GlPainter() {
  if (!context_->MakeCurrent()) return;
  const GlFunctions& gl = context_->gl();
  gl.glDeleteTextures(1, &texture_);
  gl.glDeleteBuffers(1, &vbo_);
  gl.glDeleteVertexArrays(1, &vao_);
  gl.glDeleteProgram(program_);
  gl.glDeleteRenderbuffers(1, &resolve_color_);
  gl.glDeleteFramebuffers(1, &resolve_fbo_);
  gl.glDeleteRenderbuffers(1, &msaa_depth_);
  gl.glDeleteRenderbuffers(1, &msaa_color_);
  gl.glDeleteFramebuffers(1, &msaa_fbo_);
}

void GlPainter::UploadAtlas(const std::vector<std::uint8_t>& coverage) {
  const GlFunctions& gl = context_->gl();
  gl.glBindTexture(GL_TEXTURE_2D, texture_);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_size_px_, atlas_size_px_, 0, GL_RED,
                  GL_UNSIGNED_BYTE, coverage.data());
}

void GlPainter::DrawVertices(const std::vector<Vertex>& vertices) {
  if (vertices.empty()) return;
  const GlFunctions& gl = context_->gl();
  gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                  vertices.data(), GL_STREAM_DRAW);
  gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

Status GlPainter::Draw(const std::vector<Vertex>& scene, const std::vector<Vertex>& overlay,
                       const Color& background, Image* image) {
  if (!context_->MakeCurrent()) return Status::Error("cannot make the GL context current");
  const GlFunctions& gl = context_->gl();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl.glViewport(0, 0, width_px_, height_px_);
  gl.glClearColor(background.r, background.g, background.b, background.a);
  gl.glClearDepth(1.0);
  gl.glDepthMask(GL_TRUE);  // glClear honours the mask, and the overlay pass left it off
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glUseProgram(program_);
  gl.glUniform2f(size_uniform_, static_cast<float>(width_px_), static_cast<float>(height_px_));
  gl.glBindVertexArray(vao_);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, texture_);
  gl.glEnable(GL_BLEND);
  // Straight alpha over an opaque background; destination alpha stays 1.
  gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.glEnable(GL_MULTISAMPLE);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LEQUAL);
  gl.glDepthMask(GL_TRUE);
  DrawVertices(scene);
  gl.glDisable(GL_DEPTH_TEST);
  gl.glDepthMask(GL_FALSE);
  DrawVertices(overlay);

  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  gl.glBlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_,
                       GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image result(width_px_, height_px_);
  std::vector<std::uint8_t> bottom_up(result.rgba.size());
  gl.glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
    return Status::Error("GL error " + std::to_string(error) + " while drawing");
  }
  // GL's first row is the bottom one; Image's is the top.
  const std::size_t row_bytes = static_cast<std::size_t>(width_px_) * 4;
  for (int y = 0; y < height_px_; ++y) {
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>((height_px_ - 1 - y) * row_bytes),
                row_bytes, result.rgba.begin() + static_cast<std::ptrdiff_t>(y * row_bytes));
  }
  *image = std::move(result);
  return Status::Ok();
}

}  // namespace rotorwake::render::internal
