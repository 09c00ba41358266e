name: "r2-containers-pantry-jars"
batch: "reading-r2"
style: "containers"
description: "Along the back of the kitchen counter there's a row of jars, left to right: a jar of rice, a jar of pasta, a jar of coffee beans, and a jar with five cookies in it. In front of the jars is a tray holding two teacups, and each cup has a teabag in it. Off to the right stands an open box of cereal."
requests:
  - text: "the coffee"
    targets: ["jar-coffee"]
  - text: "a cookie"
    targets: ["cookie-1", "cookie-2", "cookie-3", "cookie-4", "cookie-5"]
  - text: "a teabag"
    targets: ["teabag-1", "teabag-2"]
  - text: "the jar of sugar"
    targets: []
objects:
  - id: "jar-rice"
    category: "jar"
    position: [-0.3, 0.7, 0.08]
    contents: "rice"
  - id: "jar-pasta"
    category: "jar"
    position: [-0.15, 0.7, 0.08]
    contents: "pasta"
  - id: "jar-coffee"
    category: "jar"
    position: [0.0, 0.7, 0.08]
    contents: "coffee bean"
  - id: "jar-cookies"
    category: "jar"
    position: [0.15, 0.7, 0.08]
  - id: "cookie-1"
    category: "cookie"
    position: [0.12, 0.7, 0.03]
    in: "jar-cookies"
  - id: "cookie-2"
    category: "cookie"
    position: [0.15, 0.7, 0.03]
    in: "jar-cookies"
  - id: "cookie-3"
    category: "cookie"
    position: [0.18, 0.7, 0.03]
    in: "jar-cookies"
  - id: "cookie-4"
    category: "cookie"
    position: [0.135, 0.7, 0.06]
    in: "jar-cookies"
  - id: "cookie-5"
    category: "cookie"
    position: [0.165, 0.7, 0.06]
    in: "jar-cookies"
  - id: "tray-1"
    category: "tray"
    position: [0.0, 0.4, 0.01]
  - id: "cup-1"
    category: "teacup"
    position: [-0.08, 0.4, 0.05]
    rests_on: "tray-1"
  - id: "cup-2"
    category: "teacup"
    position: [0.08, 0.4, 0.05]
    rests_on: "tray-1"
  - id: "teabag-1"
    category: "teabag"
    position: [-0.08, 0.4, 0.04]
    in: "cup-1"
  - id: "teabag-2"
    category: "teabag"
    position: [0.08, 0.4, 0.04]
    in: "cup-2"
  - id: "box-1"
    category: "box"
    position: [0.38, 0.5, 0.12]
    contents: "cereal"
    state: "open"
