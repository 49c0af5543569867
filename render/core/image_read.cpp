#include "render/core/image_read.h"

#include <algorithm>

#include "render/core/image_module.h"

namespace eyetooth::imageio {

const char* readerFor(ImageFileKind kind) {
  switch (kind) {
    case ImageFileKind::Exr: return "openexr";
    case ImageFileKind::Png: return "png";
    case ImageFileKind::Jpeg: return "jpeg";
    case ImageFileKind::Hdr: return "hdr";
    case ImageFileKind::Unknown: return nullptr;
  }
  return nullptr;
}

std::string open(const char* format, const std::string& path, const unsigned char* memory, size_t size,
                 std::unique_ptr<Input>& in) {
  in.reset();
  const std::string f = format ? format : "";
  std::string e;
  if (f == "openexr") e = openExr(path, memory, size, in);
  else if (f == "png") e = openPng(path, memory, size, in);
  else if (f == "jpeg" || f == "hdr") {
    try {
      e = imageModule(format).open(format, path, memory, size, in);
    } catch (const std::exception& x) {
      e = x.what();
    }
  } else e = "no reader for '" + f + "' images";
  if (!e.empty()) in.reset();
  else if (!in || in->header().width <= 0 || in->header().height <= 0 || in->header().channels.empty()) {
    in.reset();
    e = "image has no pixels";
  }
  return e;
}

namespace {

struct Rgba {
  int ch[4];  // file channel of R, G, B, A (-1: A missing)
};

Rgba rgbaChannels(const Header& h, bool alphaFromLast) {
  const int nc = int(h.channels.size());
  Rgba s{{findChannel(h, "R"), findChannel(h, "G"), findChannel(h, "B"), findChannel(h, "A")}};
  if (s.ch[0] < 0) s.ch[0] = 0;
  if (s.ch[1] < 0) s.ch[1] = nc >= 3 ? 1 : s.ch[0];
  if (s.ch[2] < 0) s.ch[2] = nc >= 3 ? 2 : s.ch[0];
  if (s.ch[3] < 0 && alphaFromLast && (nc == 2 || nc == 4)) s.ch[3] = nc - 1;
  return s;
}

std::string claimed(const Header& h, int n, size_t bytes, size_t maxBytes) {
  return "image claims " + std::to_string(h.width) + "x" + std::to_string(h.height) +
         (n > 1 ? " x " + std::to_string(n) + " channels (" : " (") + std::to_string(bytes >> 20) +
         " MiB as float), over the limit of " + std::to_string(maxBytes >> 20) + " MiB";
}

std::string outOfMemory(const Header& h) {
  return "out of memory for " + std::to_string(h.width) + "x" + std::to_string(h.height) + " pixels";
}

}  // namespace

size_t readBytes(const Header& h) { return size_t(h.width) * size_t(h.height) * 4 * sizeof(float); }

std::string readRgba(Input& in, size_t maxBytes, bool alphaFromLast, Image& out) {
  const Header& h = in.header();
  // What the header claims, checked before anything is allocated: a header may claim
  // 8192x4096 x 16 channels in a file of a few bytes.
  const size_t bytes = readBytes(h);
  if (bytes > maxBytes) return claimed(h, 4, bytes, maxBytes);
  const Rgba s = rgbaChannels(h, alphaFromLast);
  std::vector<int> read;  // the file channels read, each once
  int slot[4];
  for (int c = 0; c < 4; ++c) {
    if (s.ch[c] < 0) {
      slot[c] = -1;
      continue;
    }
    auto it = std::find(read.begin(), read.end(), s.ch[c]);
    slot[c] = int(it - read.begin());
    if (it == read.end()) read.push_back(s.ch[c]);
  }
  try {
    const size_t n = size_t(h.width) * size_t(h.height);
    Image img(h.width, h.height, 4, Image::Uninitialized{});  // every value is read or set below
    if (read.size() == 4 && slot[0] == 0 && slot[1] == 1 && slot[2] == 2 && slot[3] == 3) {
      if (auto e = in.read(0, h.height, read, img.pixels.data()); !e.empty()) return e;
    } else {
      std::vector<float> raw(n * read.size());
      if (auto e = in.read(0, h.height, read, raw.data()); !e.empty()) return e;
      for (size_t p = 0; p < n; ++p)
        for (int c = 0; c < 4; ++c)
          img.pixels[p * 4 + size_t(c)] = slot[c] >= 0 ? raw[p * read.size() + size_t(slot[c])] : 1.0f;
    }
    out = std::move(img);
  } catch (const std::bad_alloc&) {
    return outOfMemory(h);
  }
  return "";
}

int findChannel(const Header& h, const std::string& name) {
  for (size_t i = 0; i < h.channels.size(); ++i)
    if (h.channels[i] == name) return int(i);
  return -1;
}

std::string readChannel(Input& in, int channel, size_t maxBytes, Image& out) {
  const Header& h = in.header();
  if (channel < 0 || channel >= int(h.channels.size())) return "no such channel";
  const size_t bytes = size_t(h.width) * size_t(h.height) * sizeof(float);
  if (bytes > maxBytes) return claimed(h, 1, bytes, maxBytes);
  try {
    Image img(h.width, h.height, 1, Image::Uninitialized{});  // read whole below
    if (auto e = in.read(0, h.height, {channel}, img.pixels.data()); !e.empty()) return e;
    out = std::move(img);
  } catch (const std::bad_alloc&) {
    return outOfMemory(h);
  }
  return "";
}

}  // namespace eyetooth::imageio
