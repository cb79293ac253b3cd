"""Energy that adds up (issue 30, docs/powertrain.md): per cell, the steps whose commanded speed the
traction limit cut (the ego's, and every car's) and the vehicle-steps whose battery energy fell
short of the wheels' work (the energy balance, spec section 8: the ego's, and the cars' where
their energy is counted). A campaign with a violating step fails `ecosim eval --check`."""


def section(doc, metrics, label):
    doc.h(2, "Energy balance and the traction limit")
    have = [m for m in metrics.values() if m.get("balance_violations") is not None]
    if not have:
        doc.p("Not in this database: its episodes were stored before results schema 8 (issue 30), "
              "which counts the energy balance and the traction limit's cuts.")
        return
    total = sum(m["balance_violations"] for m in have)
    cells = sum(1 for m in have if m["balance_violations"] > 0)
    doc.p(f"Every vehicle at every step must draw from its battery at least the change of its "
          f"kinetic energy plus its road-load work, since every efficiency is at most 1. In this "
          f"campaign: **{total} violating vehicle-steps** ({cells} of {len(have)} cells with any). "
          f"The traction limit (`kinematics.powertrain_limit`) cuts a command the vehicle's motor "
          f"or brakes cannot deliver to what they can; the columns count the steps it cut.")
    rows = []
    for (p, e, c), m in metrics.items():
        if m.get("balance_violations") is None:
            continue
        rows.append([label(p), e, c, m["episodes"], m["limit_cut_steps"],
                     m["cars_limit_cut_steps"], m["balance_violations"]])
    doc.table(["policy", "traffic", "n_c", "episodes", "ego steps cut", "car steps cut",
               "violating vehicle-steps"], rows)
