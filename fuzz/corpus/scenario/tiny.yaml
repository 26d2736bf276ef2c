name: tiny
model: model/scene.xml
controller: {name: stand}
duration: 0.1
