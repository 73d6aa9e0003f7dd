#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace icedem::render {

namespace {

// Polynomial fits of matplotlib's viridis and inferno (Matt Zucker, CC0) and Google's
// Turbo (Mikhailov 2019): accurate to within a couple of 8-bit steps.
Rgb poly6(float t, const float c[7][3]) {
  Rgb o;
  float* out[3] = {&o.r, &o.g, &o.b};
  for (int k = 0; k < 3; ++k) {
    float v = c[6][k];
    for (int i = 5; i >= 0; --i) v = v * t + c[i][k];
    *out[k] = std::clamp(v, 0.0f, 1.0f);
  }
  return o;
}

constexpr float kViridis[7][3] = {{0.2777273272234177f, 0.005407344544966578f, 0.3340998053353061f},
                                  {0.1050930431085774f, 1.404613529898575f, 1.384590162594685f},
                                  {-0.3308618287255563f, 0.214847559468213f, 0.09509516302823659f},
                                  {-4.634230498983486f, -5.799100973351585f, -19.33244095627987f},
                                  {6.228269936347081f, 14.17993336680509f, 56.69055260068105f},
                                  {4.776384997670288f, -13.74514537774601f, -65.35303263337234f},
                                  {-5.435455855934631f, 4.645852612178535f, 26.3124352495832f}};
constexpr float kInferno[7][3] = {
    {0.0002189403691192265f, 0.001651004631001012f, -0.01948089843709184f},
    {0.1065134194856116f, 0.5639564367884091f, 3.932712388889277f},
    {11.60249308247187f, -3.972853965665698f, -15.9423941062914f},
    {-41.70399613139459f, 17.43639888205313f, 44.35414519872813f},
    {77.162935699427f, -33.40235894210092f, -81.80730925738993f},
    {-71.31942824499214f, 32.62606426397723f, 73.20951985803202f},
    {25.13112622477341f, -12.24266895238567f, -23.07032500287172f}};

Rgb turbo(float t) {
  const float r =
      0.13572138f +
      t * (4.61539260f +
           t * (-42.66032258f + t * (132.13108234f + t * (-152.94239396f + t * 59.28637943f))));
  const float g =
      0.09140261f +
      t * (2.19418839f +
           t * (4.84296658f + t * (-14.18503333f + t * (4.27729857f + t * 2.82956604f))));
  const float b =
      0.10667330f +
      t * (12.64194608f +
           t * (-60.58204836f + t * (110.36276771f + t * (-89.90310912f + t * 27.34824973f))));
  return {std::clamp(r, 0.0f, 1.0f), std::clamp(g, 0.0f, 1.0f), std::clamp(b, 0.0f, 1.0f)};
}

// Moreland's diverging cool-warm, by linear interpolation of five anchors.
Rgb coolwarm(float t) {
  static const Rgb k[5] = {{0.230f, 0.299f, 0.754f},
                           {0.552f, 0.690f, 0.996f},
                           {0.866f, 0.866f, 0.866f},
                           {0.956f, 0.604f, 0.486f},
                           {0.706f, 0.016f, 0.150f}};
  const float s = t * 4.0f;
  const int i = std::min(3, static_cast<int>(s));
  const float f = s - static_cast<float>(i);
  return {k[i].r + (k[i + 1].r - k[i].r) * f, k[i].g + (k[i + 1].g - k[i].g) * f,
          k[i].b + (k[i + 1].b - k[i].b) * f};
}

// Intact ice white, damage warm: anchors after ColorBrewer YlOrRd, starting from ice.
Rgb ice(float t) {
  static const Rgb k[5] = {{0.90f, 0.94f, 0.98f},
                           {0.99f, 0.88f, 0.42f},
                           {0.99f, 0.58f, 0.20f},
                           {0.84f, 0.22f, 0.10f},
                           {0.42f, 0.02f, 0.12f}};
  const float s = t * 4.0f;
  const int i = std::min(3, static_cast<int>(s));
  const float f = s - static_cast<float>(i);
  return {k[i].r + (k[i + 1].r - k[i].r) * f, k[i].g + (k[i + 1].g - k[i].g) * f,
          k[i].b + (k[i + 1].b - k[i].b) * f};
}

}  // namespace

Rgb colormap_sample(Colormap map, float t) {
  if (!(t >= 0.0f)) t = 0.0f;  // also catches NaN
  if (t > 1.0f) t = 1.0f;
  switch (map) {
    case Colormap::kIce:
      return ice(t);
    case Colormap::kViridis:
      return poly6(t, kViridis);
    case Colormap::kInferno:
      return poly6(t, kInferno);
    case Colormap::kTurbo:
      return turbo(t);
    case Colormap::kCoolwarm:
      return coolwarm(t);
  }
  return {};
}

const char* colormap_name(Colormap map) {
  switch (map) {
    case Colormap::kIce:
      return "ice";
    case Colormap::kViridis:
      return "viridis";
    case Colormap::kInferno:
      return "inferno";
    case Colormap::kTurbo:
      return "turbo";
    case Colormap::kCoolwarm:
      return "coolwarm";
  }
  return "?";
}

std::vector<unsigned char> colormap_table(Colormap map) {
  std::vector<unsigned char> out(256 * 4);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = colormap_sample(map, static_cast<float>(i) / 255.0f);
    out[4 * i + 0] = static_cast<unsigned char>(std::lround(c.r * 255.0f));
    out[4 * i + 1] = static_cast<unsigned char>(std::lround(c.g * 255.0f));
    out[4 * i + 2] = static_cast<unsigned char>(std::lround(c.b * 255.0f));
    out[4 * i + 3] = 255;
  }
  return out;
}

unsigned int pack_rgba(Rgb c, float alpha) {
  auto b = [](float v) {
    return static_cast<unsigned int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return b(c.r) | (b(c.g) << 8) | (b(c.b) << 16) | (b(alpha) << 24);
}

}  // namespace icedem::render
