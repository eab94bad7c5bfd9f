// The arm's chain for drawing: standard D-H rows (T = Rz(θ)·Tz(d)·Tx(a)·Rx(α), θ = offset + q)
// from the server's model. Without a model yet, the paper's AL5D lengths stand in so the view is
// never empty.

const PAPER_AL5D = { base_height_mm: 67.31, upper_arm_mm: 146.05, forearm_mm: 187.325, grip_mm: 84.5 };

export function chainFromLengths(lengths) {
  const merged = { ...PAPER_AL5D, ...Object.fromEntries(Object.entries(lengths ?? {}).filter(([, v]) => typeof v === 'number')) };
  return {
    rows: [
      { a_mm: 0, alpha_deg: 90, d_mm: merged.base_height_mm, theta_offset_deg: 0 },
      { a_mm: merged.upper_arm_mm, alpha_deg: 0, d_mm: 0, theta_offset_deg: 0 },
      { a_mm: merged.forearm_mm, alpha_deg: 0, d_mm: 0, theta_offset_deg: 0 },
      { a_mm: 0, alpha_deg: 90, d_mm: 0, theta_offset_deg: 90 },
      { a_mm: 0, alpha_deg: 0, d_mm: merged.grip_mm, theta_offset_deg: 0 },
    ],
    tool_mm: 0,
  };
}

export function chainFromModel(model) {
  if (model?.dh?.length >= 5) return { rows: model.dh.slice(0, 5), tool_mm: model.tool_mm ?? 0 };
  return chainFromLengths({
    base_height_mm: model?.base_height_mm || undefined,
    upper_arm_mm: model?.upper_arm_mm ?? undefined,
    forearm_mm: model?.forearm_mm ?? undefined,
    grip_mm: model?.grip_mm ?? undefined,
  });
}
