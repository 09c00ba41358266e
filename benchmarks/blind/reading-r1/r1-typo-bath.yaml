name: r1-typo-bath
batch: reading-r1
style: typos
description: "on the bathrom shelf: a hairbrsuh, a tooth brush, a comb, a tube of toothpsate, and 2 towles, one white one grey. the comb is betwen the hairbrush and the tooth brush."
requests:
  - text: "the comb"
    targets: ["comb-1"]
  - text: "a towel"
    targets: ["towel-white", "towel-grey"]
  - text: "the grey towel"
    targets: ["towel-grey"]
  - text: "something to do my hair with"
    targets: ["hairbrush-1", "comb-1"]
objects:
  - {id: "hairbrush-1", category: "hairbrush", position: [-0.3, 0.35, 0.02]}
  - {id: "comb-1", category: "comb", position: [-0.2, 0.35, 0.005]}
  - {id: "tb-1", category: "toothbrush", position: [-0.1, 0.35, 0.01]}
  - {id: "tube-1", category: "tube", position: [0.05, 0.35, 0.02], contents: "toothpaste"}
  - {id: "towel-white", category: "towel", position: [0.2, 0.4, 0.03], color: "white"}
  - {id: "towel-grey", category: "towel", position: [0.36, 0.4, 0.03], color: "grey"}
