#include "assets/gltf_animation.h"

#include <algorithm>

#include "assets/gltf_accessor.h"

namespace pbr::gltf {
namespace {

std::vector<float> readFloats(const Context& ctx, int accessor, const std::string& where,
                              const std::string& use, unsigned allowed, int& components) {
    const AccessorView view = viewAccessor(ctx, accessor, where, use, allowed);
    components = view.components;
    std::vector<float> out(view.count * size_t(view.components));
    forEachElement(view, [&](size_t i, const float* v) {
        for (int c = 0; c < view.components; ++c)
            out[i * size_t(view.components) + size_t(c)] = v[c];
    });
    return out;
}

AnimationChannel convertChannel(const Context& ctx, const tinygltf::Animation& anim,
                                size_t channelIndex, const std::string& animWhere) {
    const tinygltf::AnimationChannel& src = anim.channels[channelIndex];
    const std::string where = animWhere + ".channels[" + std::to_string(channelIndex) + "]";
    AnimationChannel ch;
    ch.node = src.target_node;
    if (!inRange(ch.node, ctx.doc.nodes.size()))
        fail(ctx, where,
             "target node " + std::to_string(ch.node) + " out of range (" +
                 std::to_string(ctx.doc.nodes.size()) + " nodes)");
    if (src.target_path == "translation")
        ch.path = AnimationPath::Translation;
    else if (src.target_path == "rotation")
        ch.path = AnimationPath::Rotation;
    else if (src.target_path == "scale")
        ch.path = AnimationPath::Scale;
    else if (src.target_path == "weights")
        ch.path = AnimationPath::Weights;
    else
        fail(ctx, where, "unknown target path \"" + src.target_path + "\"");
    if (!ctx.doc.nodes[size_t(ch.node)].matrix.empty() && ch.path != AnimationPath::Weights)
        fail(ctx, where,
             "animates node " + std::to_string(ch.node) +
                 ", which has a matrix (glTF requires TRS)");
    if (!inRange(src.sampler, anim.samplers.size()))
        fail(ctx, where, "sampler " + std::to_string(src.sampler) + " out of range");
    const tinygltf::AnimationSampler& sampler = anim.samplers[size_t(src.sampler)];
    const std::string samplerWhere = animWhere + ".samplers[" + std::to_string(src.sampler) + "]";
    if (sampler.interpolation == "STEP")
        ch.interpolation = AnimationInterpolation::Step;
    else if (sampler.interpolation == "CUBICSPLINE")
        ch.interpolation = AnimationInterpolation::CubicSpline;
    else if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR")
        ch.interpolation = AnimationInterpolation::Linear;
    else
        fail(ctx, samplerWhere, "unknown interpolation \"" + sampler.interpolation + "\"");

    int inputComponents = 0;
    ch.times = readFloats(ctx, sampler.input, samplerWhere, "input", kScalar, inputComponents);
    if (ch.times.empty()) fail(ctx, samplerWhere, "input has no keyframes");
    for (size_t i = 1; i < ch.times.size(); ++i)
        if (!(ch.times[i] > ch.times[i - 1]))
            fail(ctx, samplerWhere,
                 "input times must increase strictly (key " + std::to_string(i) + ")");
    const unsigned allowed = ch.path == AnimationPath::Rotation  ? kVec4
                             : ch.path == AnimationPath::Weights ? kScalar
                                                                 : kVec3;
    int components = 0;
    ch.values = readFloats(ctx, sampler.output, samplerWhere, "output", allowed, components);
    const size_t perKey = ch.interpolation == AnimationInterpolation::CubicSpline ? 3 : 1;
    const size_t elements = ch.values.size() / size_t(components);
    if (ch.path == AnimationPath::Weights) {
        if (elements % (ch.times.size() * perKey) != 0)
            fail(ctx, samplerWhere,
                 "output count " + std::to_string(elements) + " is not a multiple of the " +
                     std::to_string(ch.times.size() * perKey) + " keyframe values");
        ch.components = int(elements / (ch.times.size() * perKey));
    } else {
        ch.components = components;
        if (elements != ch.times.size() * perKey)
            fail(ctx, samplerWhere,
                 "output has " + std::to_string(elements) + " values for " +
                     std::to_string(ch.times.size()) + " keyframes (expected " +
                     std::to_string(ch.times.size() * perKey) + ")");
    }
    return ch;
}

}  // namespace

void convertAnimations(const Context& ctx, Model& model) {
    for (size_t a = 0; a < ctx.doc.animations.size(); ++a) {
        const tinygltf::Animation& src = ctx.doc.animations[a];
        const std::string where = element("animations", a, src.name);
        Animation anim;
        anim.name = src.name;
        for (size_t c = 0; c < src.channels.size(); ++c) {
            if (src.channels[c].target_node < 0) continue;  // extension-defined target
            anim.channels.push_back(convertChannel(ctx, src, c, where));
            anim.duration = std::max(anim.duration, anim.channels.back().times.back());
        }
        model.animations.push_back(std::move(anim));
    }
}

}  // namespace pbr::gltf
