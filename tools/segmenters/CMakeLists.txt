# Reference clients of the external segmenter protocol (docs/segmenter-protocol.md). The Python
# ones need no build; the C++ peer shows the protocol without Python and is the protocol tests'
# misbehaving child. It uses nothing of the project on purpose.
add_executable(segmenter_peer cpp_peer/segmenter_peer.cpp)
ob_set_warnings(segmenter_peer)
