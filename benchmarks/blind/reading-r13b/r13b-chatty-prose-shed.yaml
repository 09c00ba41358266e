name: r13b-chatty-prose-shed
batch: "reading-r13b"
style: "chatty-prose"
description: >
  So this is the potting bench out in the shed, which Derek insists on calling his
  office, bless him, and he's been out there every single evening since the clocks
  went forward. His green gardening gloves are on the left where he always drops
  them, and the trowel with the red handle is lying just in front of them. In the
  middle there's a seed tray with his tomato seedlings, which he talks to, I'm
  not even joking. Behind that is the old watering can, the one that leaks, I've
  told him a hundred times to get a new one. There's a ball of twine somewhere on
  the right, and his little radio that only picks up the one station, and a packet
  of sunflower seeds he bought at the garden centre last week and still hasn't
  opened. Oh, and his flask of tea, which will be stone cold by now, is right at
  the back.
requests:
  - text: hand me the trowel
    targets: [trowel-1]
  - text: the packet of seeds
    targets: [packet-1]
  - text: something to water the plants with
    targets: [can-1]
  - text: Derek's gloves
    targets: [gloves-1]
  - text: pass me the secateurs
    targets: []
  - text: the twine
    targets: [twine-1]
objects:
  - id: gloves-1
    category: gloves
    position: [-0.45, 0.35, 0.01]
    color: green
    kind: gardening
    owner: derek
  - id: trowel-1
    category: trowel
    position: [-0.40, 0.18, 0.02]
    handle: red
  - id: tray-1
    category: seed tray
    position: [0.00, 0.30, 0.03]
    contents: tomato seedlings
  - id: can-1
    category: watering can
    position: [0.00, 0.55, 0.12]
    state: leaky
  - id: twine-1
    category: twine
    position: [0.35, 0.25, 0.04]
  - id: radio-1
    category: radio
    position: [0.45, 0.50, 0.07]
  - id: packet-1
    category: packet
    position: [0.30, 0.12, 0.005]
    contents: sunflower seeds
    state: unopened
  - id: flask-1
    category: flask
    position: [0.20, 0.70, 0.12]
    contents: tea
    state: cold
