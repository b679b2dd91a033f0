// A three-channel host: one eye, three display channels side by side (left, centre,
// right), each its own view (yawed 50 degrees apart) with an off-axis frustum that looks
// further down than up, as a simulator's image generator builds a 150 x 34 degree view.
// Each channel is a viewport of one image; tarmac draws the scene's ground and its
// markings into each, with standard depth. Writes one PNG.
//
//   tarmac_three_channel_host OUT.png [SCENE.glb | SCENE.dat ICAO]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "example_device.h"
#include "tarmac/tarmac.h"

int main(int argc, char** argv) {
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
        std::fprintf(argc < 2 ? stderr : stdout, "usage: tarmac_three_channel_host OUT.png [SCENE.glb | SCENE.dat ICAO]\n");
        return argc < 2 ? 2 : 0;
    }
    return example::run("tarmac_three_channel_host", [&] {
        example::Device d;
        example::createDevice(d);
        const uint32_t channelWidth = 480, height = 320, width = 3 * channelWidth;
        const VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB, depthFormat = VK_FORMAT_D32_SFLOAT;
        example::Image color = example::createImage(d, width, height, colorFormat,
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        example::Image depth = example::createImage(d, width, height, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
        {
            auto ctx = tarmac::Context::create(example::hostDevice(d));
            tarmac::SceneData scene = argc > 2 ? tarmac::SceneData::load(argv[2], argc > 3 ? argv[3] : "")
                                               : tarmac::SceneData::defaultAirport();
            ctx->setScene(tarmac::prepareScene(scene));
            tarmac::TargetId target = ctx->addTarget({colorFormat, depthFormat});

            // On short final to runway 09, 120 m out and 8 m up.
            const double eye[3] = {-1620, -3, 8}, ahead[3] = {400, 3, -8};
            tarmac::ViewDesc views[3];
            for (int i = 0; i < 3; ++i) {
                double yaw = (1 - i) * 50.0 * M_PI / 180; // left channel turned left
                double c = std::cos(yaw), s = std::sin(yaw);
                std::array<double, 3> target3 = {eye[0] + c * ahead[0] - s * ahead[1], eye[1] + s * ahead[0] + c * ahead[1],
                                                 eye[2] + ahead[2]};
                views[i].view = tarmac::lookAt({eye[0], eye[1], eye[2]}, target3);
                // 50 degrees across each; 22 below the axis and 12 above it.
                views[i].projection = tarmac::frustum(-25, 25, -22, 12, 0.05, false);
                views[i].viewport = {{int32_t(i * channelWidth), 0}, {channelWidth, height}};
                views[i].paintSky = true; // where a channel sees over the horizon
            }
            std::array<float, 3> ground = ctx->groundColor();
            example::submitAndWait(d, [&](VkCommandBuffer cmd) {
                ctx->beginFrame(cmd, 0);
                example::beginRendering(cmd, color, depth, ground, 1); // standard depth: 1 is infinitely far
                for (const tarmac::ViewDesc& v : views) { // one draw per channel, in its viewport
                    ctx->recordGround(cmd, target, v);
                    ctx->recordMarkings(cmd, target, v);
                }
                example::endRendering(cmd, color);
                ctx->endFrame(cmd);
            });
        }
        example::writePng(d, color, argv[1]);
        example::destroyImage(d, depth);
        example::destroyImage(d, color);
        int code = example::finish(d);
        example::destroyDevice(d);
        return code;
    });
}
