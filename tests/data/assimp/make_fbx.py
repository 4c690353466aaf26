# Writes box-zup-cm.fbx (Blender 3.4, Debian's `blender`):
#   blender -b --factory-startup --python tests/data/assimp/make_fbx.py
# A 100 x 200 x 300 cm box standing on the ground (its centre 150 cm up), in a centimetre scene
# exported with Z up, so the FBX carries UnitScaleFactor 1 (cm) and UpAxis 2 (Z); material
# "paint": base colour (0.2, 0.4, 0.6), roughness 0.25.
import os
import bpy

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "box-zup-cm.fbx")
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.context.scene.unit_settings.system = 'METRIC'
bpy.context.scene.unit_settings.scale_length = 0.01
bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0, 0, 150))
box = bpy.context.active_object
box.name = "box"
box.scale = (100.0, 200.0, 300.0)
bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
mat = bpy.data.materials.new("paint")
mat.use_nodes = True
bsdf = mat.node_tree.nodes["Principled BSDF"]
bsdf.inputs["Base Color"].default_value = (0.2, 0.4, 0.6, 1.0)
bsdf.inputs["Metallic"].default_value = 0.5
bsdf.inputs["Roughness"].default_value = 0.25
box.data.materials.append(mat)
bpy.ops.export_scene.fbx(filepath=out, axis_forward='Y', axis_up='Z', apply_unit_scale=True,
                         bake_anim=False, add_leaf_bones=False, embed_textures=False)
