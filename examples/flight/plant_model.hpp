#pragma once
// The plant's physical coefficients, nominal by default (aircraft_parameters.hpp). A campaign
// draws them within a band around the nominal values to fly a plant that differs from the
// controller's model; the controller always keeps the nominal model.
#include "aircraft_parameters.hpp"

namespace flight {

struct PlantModel {
  double mass = aircraft::m;
  Vec3 inertia = aircraft::inertia;
  double CLa = aircraft::CLa;
  double CD0 = aircraft::CD0;
  // The moment coefficients of the roll, pitch and yaw torques.
  double CRu = aircraft::CRu, CR1 = aircraft::CR1, CR3 = aircraft::CR3;
  double CPu = aircraft::CPu, CPT = aircraft::CPT, CPa = aircraft::CPa;
  double CYu = aircraft::CYu, CY1 = aircraft::CY1, CYT = aircraft::CYT;
};

}  // namespace flight
