// A scene for camera-field evaluation with another ray tracer (POV-Ray 3.7): procedural
// textures, a mirror ball, a glass ball, soft area light. scripts/povray_field.sh renders it
// (its default scene) with one pinhole camera per grid point, added after this file; the field
// lies in the plane z = 0, cameras looking along +z. POV-Ray is left-handed with y up; the
// script maps a POV point (x, y, z) to rayset's world (x, -y, z), so image y is down.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

background { color rgb <0.05, 0.06, 0.09> }
light_source { <-2.5, 4.5, -1.5> color rgb 1.1
  area_light <0.6, 0, 0>, <0, 0, 0.6>, 4, 4 adaptive 1 }
light_source { <3, 2.5, 0.5> color rgb 0.35 shadowless }

#declare Matte = finish { ambient 0.12 diffuse 0.8 }

// Floor: a tiled checker with marble veins.
plane { y, -0.9
  texture {
    pigment { checker color rgb <0.78, 0.74, 0.66> color rgb <0.22, 0.27, 0.33> scale 0.45 }
    finish { Matte }
  }
  texture {
    pigment { marble turbulence 1.2 scale 0.7
      color_map { [0 color rgbt <0.1, 0.1, 0.1, 0.6>] [0.5 color rgbt 1] [1 color rgbt <0.3, 0.2, 0.1, 0.7>] } }
    finish { Matte }
  }
}

// Back wall: granite.
plane { z, 6.5
  pigment { granite scale 1.6
    color_map { [0 color rgb <0.35, 0.42, 0.5>] [0.4 color rgb <0.75, 0.7, 0.6>] [1 color rgb <0.2, 0.18, 0.16>] } }
  finish { Matte }
}

// A mirror ball.
sphere { <-0.75, -0.35, 3.4>, 0.55
  pigment { color rgb <0.85, 0.87, 0.9> }
  finish { ambient 0 diffuse 0.1 reflection { 0.75 } specular 0.8 roughness 0.004 }
}

// A glass ball.
sphere { <0.55, -0.5, 2.7>, 0.4
  pigment { color rgbf <0.96, 0.99, 1.0, 0.92> }
  finish { ambient 0 diffuse 0.05 specular 0.9 roughness 0.002 reflection { 0.05, 0.6 fresnel on } conserve_energy }
  interior { ior 1.5 }
}

// A wooden crate, turned.
box { <-0.35, -0.9, -0.35>, <0.35, -0.2, 0.35>
  pigment { wood turbulence 0.06 scale 0.08 rotate x * 90
    color_map { [0 color rgb <0.55, 0.33, 0.14>] [0.7 color rgb <0.8, 0.58, 0.32>] [1 color rgb <0.45, 0.25, 0.1>] } }
  finish { Matte }
  rotate y * 32
  translate <1.35, 0, 4.1>
}

// A column of agate.
cylinder { <-1.9, -0.9, 4.9>, <-1.9, 1.2, 4.9>, 0.32
  pigment { agate scale 0.5 }
  finish { Matte specular 0.3 roughness 0.02 }
}

// A low textured slab in front.
box { <-0.6, -0.9, 1.9>, <-0.05, -0.72, 2.35>
  pigment { bozo scale 0.06
    color_map { [0 color rgb <0.8, 0.2, 0.15>] [0.5 color rgb <0.95, 0.85, 0.3>] [1 color rgb <0.2, 0.45, 0.7>] } }
  finish { Matte }
}
