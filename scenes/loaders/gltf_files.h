// What psplat settles about a glTF file before and while tinygltf reads it, so that each refusal
// is one sentence of psplat's own naming the file and what is wrong, and no image refuses a file:
//  - glTF 1.0 and compressed geometry psplat does not decode: refused by name;
//  - buffers: a URI that needs the network or has another scheme, a file that is not there,
//    cannot be read or holds fewer bytes than the buffer's byteLength: refused naming the URI; a
//    file or data: URI holding more bytes than byteLength is read (tinygltf asks for equality);
//  - images psplat cannot decode (WebP, KTX2, a format stb_image does not know, a network URI, a
//    file that is not there, a buffer view past its buffer): the file is read without their
//    pixels, and the reason is kept for the warning of the material that uses them;
//  - indices without a buffer view (zeros, then their sparse values): read (tinygltf refuses them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tinygltf {
class TinyGLTF;
}

namespace psplat {

// A primitive's indices accessor that has no buffer view, which tinygltf refuses, is handed to it
// as this extension's "accessor" instead of "indices".
constexpr const char* kIndicesAside = "PSPLAT_indices_without_buffer_view";

struct GltfPrepared {
  std::vector<std::uint8_t> rewritten;       // the file as tinygltf is to read it; empty: unchanged
  std::map<int, std::string> imageProblems;  // image index -> why it has no pixels ("is WebP, which ...")
  std::vector<std::string> unknownRequired;  // extensionsRequired that psplat does not implement
};

// Throws psplat::Error for the refusals above.
GltfPrepared prepareGltf(const std::uint8_t* data, std::size_t size, const std::string& origin,
                         const std::string& baseDir);

// Gives `gltf` the image loader that records an undecodable image in prepared.imageProblems
// instead of failing, and the file callbacks that leave the images prepareGltf set aside unread.
// `prepared` must outlive the loading.
void useLenientImages(tinygltf::TinyGLTF& gltf, GltfPrepared& prepared);

// Whether an image's uri, as tinygltf keeps it, is one prepareGltf set aside.
bool isSetAside(const std::string& uri);

// tinygltf's error text as the end of one sentence: its lines joined by "; ", each cut to 160
// characters (a data: URI can be megabytes), no trailing newline or full stop.
std::string oneSentence(const std::string& tinygltfError);

}  // namespace psplat
