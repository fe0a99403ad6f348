// One palette for the 3D view, the legend (style.css) and the charts. The role
// colours are the DOT / PLY exports' (engine/role_colours.h): the server sends
// them in /api/config and applyRoleColours() installs them before anything is
// drawn; the values here are only what a page without a server would show.
export const ROLE_COLOURS = { object: 0x4e79a7, carrier: 0xf28e2b, unit: 0x59a14f };
export const ANSWER_COLOUR = 0xffd400;
export const SELECTED_COLOUR = 0xffffff;  // the selected node, apart from the other answers
export const CHAIN_COLOUR = 0x00c8e6;
export const DIM_COLOUR = 0x555a63;
export const BACKGROUND = 0x1b1d22;
export const CAMERA_COLOUR = 0xe377c2;
// "Look": the nodes an answer is unsure about and the camera pose proposed for them.
export const LOOK_COLOUR = 0xff4d4d;
// Chart series (candidate parents), in order of decreasing posterior.
export const SERIES = ['#ffd400', '#00c8e6', '#e377c2', '#bcbd22', '#ff7f0e', '#9467bd', '#8c564b', '#17becf'];

export function roleColour(role) {
  return ROLE_COLOURS[role] !== undefined ? ROLE_COLOURS[role] : 0xaaaaaa;
}

export const css = (hex) => `#${hex.toString(16).padStart(6, '0')}`;

// colours: /api/config's role_colours, {object: "#rrggbb", ...}. Also sets the
// legend's CSS variables (--object, --carrier, --unit).
export function applyRoleColours(colours) {
  for (const [role, text] of Object.entries(colours || {})) {
    if (!/^#[0-9a-f]{6}$/i.test(text)) continue;
    ROLE_COLOURS[role] = parseInt(text.slice(1), 16);
    document.documentElement.style.setProperty(`--${role}`, text);
  }
}
