#pragma once
/// \file A Model as bytes and back, for the processes of a distributed solve (the PETSc
/// backend's ranks build their parts of K and M from the model the driver built). Carries
/// what assembly and the constraints read: the node coordinates, beams, shells, masses,
/// springs, rigid links, supports and rotors; node names and sets stay with the driver.
/// Hand-written: the element structs are plain values, and no serialisation library is among
/// the project's dependencies (nlohmann_json's binary formats would double the size of a
/// million-node model for no gain).
#include <string>
#include <string_view>

#include "fem/model.h"

namespace tmdfe::fem {

/// The model as a byte string (native byte order: the same build reads it back).
std::string serialize_model(const Model& model);

/// The model of serialize_model; throws std::runtime_error on bytes that are not one.
Model deserialize_model(std::string_view bytes);

}  // namespace tmdfe::fem
