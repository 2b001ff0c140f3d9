// All authoring operations on water patches (thesis Chapter 4), each a lazy PatchSource that
// computes frame t from its inputs' frames on demand. See docs/authoring_ops.md.
#pragma once
#include "author/blend.h"
#include "author/composite.h"
#include "author/crop.h"
#include "author/cyclic_shift.h"
#include "author/extend.h"
#include "author/global_flow.h"
#include "author/loop.h"
#include "author/stretch.h"
