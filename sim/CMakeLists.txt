# ob_sim: the orchard world (Bullet), its rendering (OSMesa) and synthetic sensors. Uses
# pipeline/msgs only (header-only value types), so it links nothing from ob_pipeline.
