#pragma once
// The plant's physical coefficients, nominal by default (airframe.hpp). A campaign
// draws them within a band around the nominal values to fly a plant that differs from the
// controller's model; the controller always keeps the nominal model.
#include "airframe.hpp"

namespace flight {

struct PlantModel {
  double mass = airframe::m;
  Vec3 inertia = airframe::inertia;
  double CLa = airframe::CLa;
  double CD0 = airframe::CD0;
  // The moment coefficients of the roll, pitch and yaw torques.
  double CRu = airframe::CRu, CR1 = airframe::CR1, CR3 = airframe::CR3;
  double CPu = airframe::CPu, CPT = airframe::CPT, CPa = airframe::CPa;
  double CYu = airframe::CYu, CY1 = airframe::CY1, CYT = airframe::CYT;
};

}  // namespace flight
