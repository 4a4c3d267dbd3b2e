"""The IC3X vehicle thermal models (issue 11 items 6-7, seed 5.2, 6.2.4-6.2.5).

* :mod:`.flight` - the cruise and terminal flight histories and the heat fluxes they put on the
  heating stations of the body and the fin (shared by both thermal models);
* :mod:`.fin` - the FE conduction model of fin 1, its POD thermal ROM (the ThermalIc3xFin FMU's
  dataset) and the thermal basis of the fin structure's thermoelastic surrogate;
* :mod:`.body` - the same for the body (ThermalIc3xBody).
"""
