// Small FBX (ASCII 7.4) and Collada files written out by hand, for the Assimp loader's tests and
// the fuzzer's seeds: one quad (two triangles after triangulation) in a node translated by
// (0, 0, 5) file units, corners (0,0,0) (10,0,0) (10,0,20) (0,0,20), with UVs and a material.
#pragma once
#include <string>

namespace rs::test {

struct FbxGlobals {
    double unit_cm = 100.0;  // UnitScaleFactor: centimetres per file unit
    int up = 1, up_sign = 1, front = 2, front_sign = 1, coord = 0, coord_sign = 1;
};

inline std::string fbx_quad(const FbxGlobals& g) {
    const auto p = [](const char* name, const std::string& v, const char* type = "int", const char* kind = "Integer") {
        return std::string("\t\tP: \"") + name + "\", \"" + type + "\", \"" + kind + "\", \"\"," + v + "\n";
    };
    const auto i = [&](const char* name, int v) { return p(name, std::to_string(v)); };
    return std::string("; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n}\n") +
           "GlobalSettings:  {\n\tVersion: 1000\n\tProperties70:  {\n" + i("UpAxis", g.up) + i("UpAxisSign", g.up_sign) +
           i("FrontAxis", g.front) + i("FrontAxisSign", g.front_sign) + i("CoordAxis", g.coord) + i("CoordAxisSign", g.coord_sign) +
           p("UnitScaleFactor", std::to_string(g.unit_cm), "double", "Number") + "\t}\n}\n" +
           R"(Objects:  {
	Geometry: 1000, "Geometry::quad", "Mesh" {
		Vertices: *12 {
			a: 0,0,0,10,0,0,10,0,20,0,0,20
		}
		PolygonVertexIndex: *4 {
			a: 0,1,2,-4
		}
		GeometryVersion: 124
		LayerElementUV: 0 {
			Version: 101
			Name: "UVMap"
			MappingInformationType: "ByPolygonVertex"
			ReferenceInformationType: "IndexToDirect"
			UV: *8 {
				a: 0,0,1,0,1,1,0,1
			}
			UVIndex: *4 {
				a: 0,1,2,3
			}
		}
		LayerElementMaterial: 0 {
			Version: 101
			Name: ""
			MappingInformationType: "AllSame"
			ReferenceInformationType: "IndexToDirect"
			Materials: *1 {
				a: 0
			}
		}
		Layer: 0 {
			Version: 100
			LayerElement:  {
				Type: "LayerElementUV"
				TypedIndex: 0
			}
			LayerElement:  {
				Type: "LayerElementMaterial"
				TypedIndex: 0
			}
		}
	}
	Model: 2000, "Model::quad", "Mesh" {
		Version: 232
		Properties70:  {
			P: "Lcl Translation", "Lcl Translation", "", "A",0,0,5
		}
	}
	Material: 3000, "Material::red", "" {
		Version: 102
		Properties70:  {
			P: "DiffuseColor", "Color", "", "A",1,0,0
			P: "DiffuseFactor", "Number", "", "A",1
		}
	}
}
Connections:  {
	C: "OO",2000,0
	C: "OO",1000,2000
	C: "OO",3000,2000
}
)";
}

// `unit` and `up` as Collada's <unit meter="..."> and <up_axis>; the material's diffuse is the
// image `texture` (a file beside the .dae) when not empty, else red.
inline std::string collada_quad(const std::string& meter, const std::string& up, const std::string& texture = "") {
    const std::string diffuse = texture.empty() ? "<color>1 0 0 1</color>" : R"(<texture texture="t" texcoord="uv"/>)";
    const std::string images = texture.empty() ? "" : R"(<library_images><image id="tex"><init_from>)" + texture +
                                                          "</init_from></image></library_images>\n";
    const std::string params = texture.empty() ? "" : R"(<newparam sid="s"><surface type="2D"><init_from>tex</init_from></surface></newparam>
    <newparam sid="t"><sampler2D><source>s</source></sampler2D></newparam>)";
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" + meter + R"("/><up_axis>)" + up + R"(</up_axis></asset>
  )" + images + R"(<library_effects><effect id="red-fx"><profile_COMMON>)" + params + R"(
    <technique sid="common"><lambert><diffuse>)" + diffuse + R"(</diffuse></lambert></technique>
  </profile_COMMON></effect></library_effects>
  <library_materials><material id="red" name="red"><instance_effect url="#red-fx"/></material></library_materials>
  <library_geometries><geometry id="quad" name="quad"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 10 0 0 10 0 20 0 0 20</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <source id="t"><float_array id="ta" count="8">0 0 1 0 1 1 0 1</float_array>
      <technique_common><accessor source="#ta" count="4" stride="2"><param name="S" type="float"/><param name="T" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <polylist material="m" count="1"><input semantic="VERTEX" source="#v" offset="0"/><input semantic="TEXCOORD" source="#t" offset="1" set="0"/>
      <vcount>4</vcount><p>0 0 1 1 2 2 3 3</p></polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n" name="n"><translate>0 0 5</translate>
    <instance_geometry url="#quad"><bind_material><technique_common><instance_material symbol="m" target="#red"/></technique_common></bind_material></instance_geometry>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

}  // namespace rs::test
