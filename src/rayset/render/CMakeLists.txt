# Reconstruction by rendering (DESIGN.md, 3.3).

# Scene morphing (4.3), its own library: it needs only core/.
add_subdirectory(morph)
