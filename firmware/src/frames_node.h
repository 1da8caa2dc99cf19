/* Per-node dispatch to the generated codec (private to frames*.c): BODY(sfx, SFX) is
 * expanded once per node with the message suffix in lower and upper case. */
#ifndef FOOT_FRAMES_NODE_H
#define FOOT_FRAMES_NODE_H

#define FOOT_FOR_NODE(node, BODY, FAIL) \
  switch (node) {                       \
    case 1: BODY(lf, LF) break;         \
    case 2: BODY(rf, RF) break;         \
    case 3: BODY(lh, LH) break;         \
    case 4: BODY(rh, RH) break;         \
    default: FAIL;                      \
  }

#endif
