# walk::models: LIPM, cart-table, DCM / capture point, CMP, single rigid body; robots/*.urdf.
walk_add_library(models PUBLIC_DEPS walk::core)
