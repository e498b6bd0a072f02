// The translation unit of the targets that only hold a precompiled header
// (RaysetPrecompiledHeaders.cmake).
