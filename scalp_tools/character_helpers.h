#pragma once
// The helper geometry character generators export beside the skin, added to
// a head for tests and studies: eyeballs 1.8 cm behind the face's front at eye
// height, eyelashes in front of them, a tongue behind the lips, a hair-proxy
// shell 1 cm outside the skull (an open cap), four joint-marker cubes at the
// neck and shoulders, a shirt sheet in front of the chest; each a part of
// its own (EyeLeft, LashesLeft, Tongue, HairProxy, Joint, Shirt, ...). The
// head's own faces become the part "skin".
#include "geometry/hairline_model.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

// `head` in the head frame, metres; `landmarks` its crown and skull-cap breadth.
TriMesh add_character_helpers(const TriMesh& head, const HeadLandmarks& landmarks);

}  // namespace hairlod
