"""The compiled dynamics shared by the rigid (:mod:`wpfts.vehicle.equations`) and the rigid–flexible
(:mod:`wpfts.flexible.equations`) models: the array layouts (:mod:`.layout`), the named arrays a model is
made of (:mod:`.arrays`), the bodies' track frames, suspension and accelerations (:mod:`.bodies`), the force
of one contact patch (:mod:`.patch`) and the one fixed-step RK4 driver (:mod:`.rk4`). The models keep only
what is theirs: their right-hand side, registered with the driver for their model type."""
