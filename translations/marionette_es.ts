<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es" sourcelanguage="en">
<context>
    <name>AnimationEdit</name>
    <message>
        <source>A pose needs a name.</source>
        <translation>Una pose necesita un nombre.</translation>
    </message>
    <message>
        <source>Pose &apos;%1&apos; needs a frame of 1 or more (not %2).</source>
        <translation>La pose &apos;%1&apos; necesita un fotograma de 1 o más (no %2).</translation>
    </message>
</context>
<context>
    <name>AutoWeights</name>
    <message>
        <source>There is no skeleton to weigh the mesh to: add or insert one first.</source>
        <translation>No hay ningún esqueleto al que asignar los pesos de la malla: añada o inserte uno antes.</translation>
    </message>
    <message>
        <source>The mesh has no vertices.</source>
        <translation>La malla no tiene vértices.</translation>
    </message>
    <message>
        <source>The mesh has a vertex with a coordinate that is not a finite number.</source>
        <translation>La malla tiene un vértice con una coordenada que no es un número finito.</translation>
    </message>
    <message>
        <source>Vertex %1 does not exist.</source>
        <translation>El vértice %1 no existe.</translation>
    </message>
    <message>
        <source>A joint chosen for automatic weights does not exist.</source>
        <translation>Una articulación elegida para los pesos automáticos no existe.</translation>
    </message>
    <message>
        <source>Automatic weights were cancelled.</source>
        <translation>Se han cancelado los pesos automáticos.</translation>
    </message>
    <message>
        <source>There is no skeleton to weigh the mesh to.</source>
        <translation>No hay ningún esqueleto al que asignar los pesos de la malla.</translation>
    </message>
    <message>
        <source>A joint&apos;s position is not a finite number.</source>
        <translation>La posición de una articulación no es un número finito.</translation>
    </message>
    <message>
        <source>The skeleton has no length: all its joints are at one point.</source>
        <translation>El esqueleto no tiene longitud: todas sus articulaciones están en un mismo punto.</translation>
    </message>
    <message>
        <source>The heat equation of this mesh cannot be solved (its matrix is not positive definite).</source>
        <translation>La ecuación del calor de esta malla no se puede resolver (su matriz no es definida positiva).</translation>
    </message>
</context>
<context>
    <name>BvhFormat</name>
    <message>
        <source>BVH motion</source>
        <translation>Movimiento BVH</translation>
    </message>
    <message>
        <source>BVH files can be exported, not read</source>
        <translation>Los archivos BVH se pueden exportar, pero no leer</translation>
    </message>
    <message>
        <source>cannot write the file: %1</source>
        <translation>no se puede escribir el archivo: %1</translation>
    </message>
    <message>
        <source>the document has no skeleton to write</source>
        <translation>el documento no tiene ningún esqueleto que escribir</translation>
    </message>
    <message>
        <source>the skeleton has %1 roots; BVH allows one, so an extra root joint holds them</source>
        <translation>el esqueleto tiene %1 raíces; BVH admite una, así que una articulación raíz adicional las contiene</translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message>
        <source>marionette-cli: %1: %2</source>
        <translation>marionette-cli: %1: %2</translation>
    </message>
    <message>
        <source>Usage: %1</source>
        <translation>Uso: %1</translation>
    </message>
    <message>
        <source>Show this help.</source>
        <translation>Muestra esta ayuda.</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>argumento inesperado &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1 is required</source>
        <translation>%1 es obligatorio</translation>
    </message>
    <message>
        <source>forward kinematics: world matrices of a posed skeleton</source>
        <translation>cinemática directa: matrices de mundo de un esqueleto en una pose</translation>
    </message>
    <message>
        <source>what a model file holds: counts, influences, MS3D details</source>
        <translation>qué contiene un archivo de modelo: recuentos, influencias, detalles de MS3D</translation>
    </message>
    <message>
        <source>convert between model formats, by extension</source>
        <translation>convierte entre formatos de modelo, según la extensión</translation>
    </message>
    <message>
        <source>place a mesh at the H-Anim origin and fit a template rig</source>
        <translation>coloca una malla en el origen H-Anim y le ajusta el esqueleto de una plantilla</translation>
    </message>
    <message>
        <source>write the skinned mesh of a rigged model in a pose</source>
        <translation>escribe la malla deformada de un modelo con esqueleto en una pose</translation>
    </message>
    <message>
        <source>Usage: marionette-cli &lt;command&gt; [options]   (marionette-cli &lt;command&gt; --help)

Commands:
</source>
        <translation>Uso: marionette-cli &lt;comando&gt; [opciones]   (marionette-cli &lt;comando&gt; --help)

Comandos:
</translation>
    </message>
    <message>
        <source>marionette-cli: unknown command &apos;%1&apos;</source>
        <translation>marionette-cli: comando desconocido &apos;%1&apos;</translation>
    </message>
    <message>
        <source>marionette-cli: warning: %1: %2</source>
        <translation>marionette-cli: aviso: %1: %2</translation>
    </message>
    <message>
        <source>Denavit-Hartenberg chain: A_i and T from a table or a rig</source>
        <translation>cadena de Denavit-Hartenberg: A_i y T a partir de una tabla o de un esqueleto</translation>
    </message>
    <message>
        <source>inverse kinematics: a pose that puts a joint on a target</source>
        <translation>cinemática inversa: una pose que lleva una articulación a un objetivo</translation>
    </message>
    <message>
        <source>range-of-motion sweep of one joint as posed meshes</source>
        <translation>barrido del rango de movimiento de una articulación como mallas en pose</translation>
    </message>
    <message>
        <source>reach envelope of a joint: point cloud and voxel hull</source>
        <translation>envolvente de alcance de una articulación: nube de puntos y envolvente de vóxeles</translation>
    </message>
    <message>
        <source>automatic skin weights for a rig (bone heat, envelope)</source>
        <translation>pesos de piel automáticos para un esqueleto (calor de huesos, envolvente)</translation>
    </message>
    <message>
        <source>marionette-cli: note: %1: %2</source>
        <translation>marionette-cli: nota: %1: %2</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>Modelling and rigging editor for H-Anim humanoid virtual agents.</source>
        <translation>Editor de modelado y rigging de agentes virtuales humanoides H-Anim.</translation>
    </message>
    <message>
        <source>Render the views of FILE to the PNG &lt;out&gt; and exit.</source>
        <translation>Representar las vistas de FILE en el PNG &lt;out&gt; y salir.</translation>
    </message>
    <message>
        <source>View to render: front, side, top, perspective or quad.</source>
        <translation>Vista que representar: front, side, top, perspective o quad.</translation>
    </message>
    <message>
        <source>Screenshot size in pixels, e.g. 1280x800.</source>
        <translation>Tamaño de la captura en píxeles, p. ej. 1280x800.</translation>
    </message>
    <message>
        <source>Screenshot the whole main window instead of the views.</source>
        <translation>Capturar la ventana principal completa en lugar de las vistas.</translation>
    </message>
    <message>
        <source>Import the mesh &lt;mesh&gt; after opening.</source>
        <translation>Importar la malla &lt;mesh&gt; después de abrir.</translation>
    </message>
    <message>
        <source>Project (.ms3d) or mesh to open; none: the sample humanoid.</source>
        <translation>Proyecto (.ms3d) o malla que abrir; si no se indica, el humanoide de ejemplo.</translation>
    </message>
    <message>
        <source>Expected at most one FILE, got %1: %2</source>
        <translation>Se esperaba como mucho un FILE y se recibieron %1: %2</translation>
    </message>
    <message>
        <source>--screenshot needs a file name.</source>
        <translation>--screenshot necesita un nombre de archivo.</translation>
    </message>
    <message>
        <source>Unknown view &apos;%1&apos; (expected front, side, top, perspective or quad).</source>
        <translation>Vista desconocida &apos;%1&apos; (se espera front, side, top, perspective o quad).</translation>
    </message>
    <message>
        <source>Bad --size &apos;%1&apos; (expected WxH, each between 16 and 8192, e.g. 1280x800).</source>
        <translation>--size incorrecto &apos;%1&apos; (se espera AxH, cada uno entre 16 y 8192, p. ej. 1280x800).</translation>
    </message>
    <message>
        <source>Try &apos;marionette --help&apos;.</source>
        <translation>Pruebe &apos;marionette --help&apos;.</translation>
    </message>
    <message>
        <source>Colour the mesh by the weights of &lt;joint&gt; (joint or H-Anim name; &quot;influences&quot;: by influence count).</source>
        <translation>Colorear la malla según los pesos de &lt;joint&gt; (nombre de articulación o nombre H-Anim; &quot;influences&quot;: según el número de influencias).</translation>
    </message>
    <message>
        <source>--weights needs a joint name.</source>
        <translation>--weights necesita un nombre de articulación.</translation>
    </message>
    <message>
        <source>Shading: solid, wireframe, solid-wireframe, xray or textured.</source>
        <translation>Sombreado: solid, wireframe, solid-wireframe, xray o textured.</translation>
    </message>
    <message>
        <source>Pose the skeleton from &lt;pose.json&gt; ({&quot;angles_deg&quot;: {joint: [x, y, z]}}, the format of marionette-cli pose) before rendering.</source>
        <translation>Poner el esqueleto en la pose de &lt;pose.json&gt; ({&quot;angles_deg&quot;: {joint: [x, y, z]}}, el formato de marionette-cli pose) antes de representar.</translation>
    </message>
    <message>
        <source>Draw the limit gizmo of &lt;joint&gt; (joint or H-Anim name).</source>
        <translation>Dibujar el gizmo de límites de &lt;joint&gt; (nombre de articulación o nombre H-Anim).</translation>
    </message>
    <message>
        <source>Unknown shading &apos;%1&apos; (expected solid, wireframe, solid-wireframe, xray or textured).</source>
        <translation>Sombreado desconocido &apos;%1&apos; (se esperaba solid, wireframe, solid-wireframe, xray o textured).</translation>
    </message>
    <message>
        <source>--pose needs a file name.</source>
        <translation>--pose necesita un nombre de archivo.</translation>
    </message>
    <message>
        <source>--limits needs a joint name.</source>
        <translation>--limits necesita un nombre de articulación.</translation>
    </message>
</context>
<context>
    <name>ConvertCommand</name>
    <message>
        <source>marionette-cli convert: reads IN and writes OUT, formats chosen by extension.</source>
        <translation>marionette-cli convert: lee IN y escribe OUT; los formatos se eligen según la extensión.</translation>
    </message>
    <message>
        <source>File to read (%1).</source>
        <translation>Archivo de entrada (%1).</translation>
    </message>
    <message>
        <source>File to write (%1).</source>
        <translation>Archivo de salida (%1).</translation>
    </message>
    <message>
        <source>MS3D output that every MS3D reader accepts (no comments; Assimp refuses them), without Marionette&apos;s project data.</source>
        <translation>Salida MS3D que acepta cualquier lector de MS3D (sin comentarios; Assimp los rechaza), sin los datos de proyecto de Marionette.</translation>
    </message>
    <message>
        <source>marionette-cli convert IN OUT [--compatible]</source>
        <translation>marionette-cli convert IN OUT [--compatible]</translation>
    </message>
    <message>
        <source>--compatible only changes MS3D output; ignored</source>
        <translation>--compatible solo afecta a la salida MS3D; se ignora</translation>
    </message>
    <message numerus="yes">
        <source>%n vertices&apos; weights rounded to whole percents, as MS3D stores them</source>
        <translation>
            <numerusform>%n vértice con los pesos redondeados a porcentajes enteros, como los guarda MS3D</numerusform>
            <numerusform>%n vértices con los pesos redondeados a porcentajes enteros, como los guarda MS3D</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DhChain</name>
    <message>
        <source>Select the chain&apos;s joints first.</source>
        <translation>Seleccione antes las articulaciones de la cadena.</translation>
    </message>
    <message>
        <source>%1 is not below %2: there is no chain from %2 to %1</source>
        <translation>%1 no está por debajo de %2: no hay ninguna cadena de %2 a %1</translation>
    </message>
</context>
<context>
    <name>DhCommand</name>
    <message>
        <source>DH table (DH.json).</source>
        <translation>Tabla DH (DH.json).</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>no joint &apos;%1&apos;</source>
        <translation>no existe la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not below &apos;%2&apos;: there is no chain from %2 to %1</source>
        <translation>&apos;%1&apos; no está por debajo de &apos;%2&apos;: no hay ninguna cadena de %2 a %1</translation>
    </message>
    <message>
        <source>marionette-cli dh: Denavit-Hartenberg link matrices A_i and T = A_1…A_n, from a DH table or derived from a chain of a skeleton.</source>
        <translation>marionette-cli dh: matrices de eslabón de Denavit-Hartenberg A_i y T = A_1…A_n, a partir de una tabla DH o derivadas de una cadena de un esqueleto.</translation>
    </message>
    <message>
        <source>Skeleton (SKEL.json) or rigged model (.ms3d).</source>
        <translation>Esqueleto (SKEL.json) o modelo con esqueleto (.ms3d).</translation>
    </message>
    <message>
        <source>The chain ROOT END (two joint names; END below ROOT), with --from.</source>
        <translation>La cadena ROOT END (dos nombres de articulación; END por debajo de ROOT), con --from.</translation>
    </message>
    <message>
        <source>root end</source>
        <translation>raíz final</translation>
    </message>
    <message>
        <source>Joint angles in degrees (POSE.json), with --from.</source>
        <translation>Ángulos de las articulaciones en grados (POSE.json), con --from.</translation>
    </message>
    <message>
        <source>marionette-cli dh --table DH.json | --from MODEL.ms3d --chain ROOT END [--pose POSE.json]</source>
        <translation>marionette-cli dh --table DH.json | --from MODEL.ms3d --chain ROOT END [--pose POSE.json]</translation>
    </message>
    <message>
        <source>give either --table or --from</source>
        <translation>indique --table o --from</translation>
    </message>
    <message>
        <source>--from needs --chain ROOT END</source>
        <translation>--from necesita --chain ROOT END</translation>
    </message>
    <message>
        <source>--chain and --pose go with --from</source>
        <translation>--chain y --pose van con --from</translation>
    </message>
</context>
<context>
    <name>DhJson</name>
    <message>
        <source>link #%1: &apos;%2&apos; must be a number</source>
        <translation>eslabón #%1: &apos;%2&apos; debe ser un número</translation>
    </message>
    <message>
        <source>expected a JSON object with a &quot;links&quot; array</source>
        <translation>se esperaba un objeto JSON con un array &quot;links&quot;</translation>
    </message>
    <message>
        <source>&apos;links&apos; is missing or not an array</source>
        <translation>falta &apos;links&apos; o no es un array</translation>
    </message>
    <message>
        <source>link #%1: not an object</source>
        <translation>eslabón #%1: no es un objeto</translation>
    </message>
    <message>
        <source>link #%1: &apos;type&apos; must be &quot;revolute&quot; or &quot;prismatic&quot;</source>
        <translation>eslabón #%1: &apos;type&apos; debe ser &quot;revolute&quot; o &quot;prismatic&quot;</translation>
    </message>
</context>
<context>
    <name>FileLoader</name>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
</context>
<context>
    <name>FkCommand</name>
    <message>
        <source>marionette-cli fk: world matrices of every joint of a skeleton in a pose.</source>
        <translation>marionette-cli fk: matrices de mundo de cada articulación de un esqueleto en una pose.</translation>
    </message>
    <message>
        <source>Skeleton to pose (SKEL.json, or the rig of an .ms3d).</source>
        <translation>Esqueleto al que aplicar la pose (SKEL.json o el esqueleto de un .ms3d).</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>Joint angles in degrees (POSE.json); default: rest.</source>
        <translation>Ángulos de las articulaciones en grados (POSE.json); por defecto: reposo.</translation>
    </message>
    <message>
        <source>Clamp the angles to the joints&apos; limits first.</source>
        <translation>Restringe primero los ángulos a los límites de las articulaciones.</translation>
    </message>
    <message>
        <source>marionette-cli fk --skeleton SKEL.json|MODEL.ms3d [--pose POSE.json] [--clamp]</source>
        <translation>marionette-cli fk --skeleton SKEL.json|MODEL.ms3d [--pose POSE.json] [--clamp]</translation>
    </message>
    <message>
        <source>--skeleton is required</source>
        <translation>--skeleton es obligatorio</translation>
    </message>
</context>
<context>
    <name>FormatRegistry</name>
    <message>
        <source>All supported files (%1)</source>
        <translation>Todos los archivos admitidos (%1)</translation>
    </message>
    <message>
        <source>unsupported file type &apos;.%1&apos;</source>
        <translation>tipo de archivo no admitido &apos;.%1&apos;</translation>
    </message>
    <message>
        <source>cannot write files of type &apos;.%1&apos;</source>
        <translation>no se pueden escribir archivos de tipo &apos;.%1&apos;</translation>
    </message>
</context>
<context>
    <name>GltfFormat</name>
    <message>
        <source>accessor %1 does not exist</source>
        <translation>el accesor %1 no existe</translation>
    </message>
    <message>
        <source>accessor %1: %2</source>
        <translation>accesor %1: %2</translation>
    </message>
    <message>
        <source>unknown component type %1</source>
        <translation>tipo de componente desconocido %1</translation>
    </message>
    <message>
        <source>has %1 components per element where %2 are needed</source>
        <translation>tiene %1 componentes por elemento donde se necesitan %2</translation>
    </message>
    <message>
        <source>sparse accessors are not supported</source>
        <translation>no se admiten los accesores dispersos</translation>
    </message>
    <message>
        <source>%1 elements is more than this reader accepts (%2)</source>
        <translation>%1 elementos son más de los que admite este lector (%2)</translation>
    </message>
    <message>
        <source>buffer view %1 does not exist</source>
        <translation>la vista de búfer %1 no existe</translation>
    </message>
    <message>
        <source>buffer %1 does not exist</source>
        <translation>el búfer %1 no existe</translation>
    </message>
    <message>
        <source>byte stride %1 does not fit elements of %2 bytes</source>
        <translation>el paso en bytes %1 no encaja con elementos de %2 bytes</translation>
    </message>
    <message>
        <source>its buffer view lies outside its buffer (%1 bytes)</source>
        <translation>su vista de búfer queda fuera de su búfer (%1 bytes)</translation>
    </message>
    <message>
        <source>%1 elements do not fit in its buffer view (%2 bytes)</source>
        <translation>%1 elementos no caben en su vista de búfer (%2 bytes)</translation>
    </message>
    <message>
        <source>accessor %1: integer components where floats or normalised integers are needed</source>
        <translation>accesor %1: componentes enteras donde se necesitan flotantes o enteros normalizados</translation>
    </message>
    <message>
        <source>accessor %1: element %2 is not a finite number</source>
        <translation>accesor %1: el elemento %2 no es un número finito</translation>
    </message>
    <message>
        <source>accessor %1: unsigned integers are needed</source>
        <translation>accesor %1: se necesitan enteros sin signo</translation>
    </message>
    <message>
        <source>buffer view %1: buffer %2 does not exist</source>
        <translation>vista de búfer %1: el búfer %2 no existe</translation>
    </message>
    <message>
        <source>buffer view %1 does not fit its buffer</source>
        <translation>la vista de búfer %1 no cabe en su búfer</translation>
    </message>
    <message>
        <source>cannot write the file: %1</source>
        <translation>no se puede escribir el archivo: %1</translation>
    </message>
    <message>
        <source>glTF 2.0 binary</source>
        <translation>glTF 2.0 binario</translation>
    </message>
    <message>
        <source>glTF 2.0</source>
        <translation>glTF 2.0</translation>
    </message>
    <message>
        <source>cannot open the file: %1</source>
        <translation>no se puede abrir el archivo: %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <source>node %1 has an invalid transform</source>
        <translation>el nodo %1 tiene una transformación no válida</translation>
    </message>
    <message>
        <source>node %1 has a child %2 that does not exist</source>
        <translation>el nodo %1 tiene un hijo %2 que no existe</translation>
    </message>
    <message>
        <source>node %1 is a child of more than one node</source>
        <translation>el nodo %1 es hijo de más de un nodo</translation>
    </message>
    <message>
        <source>the node hierarchy has a cycle</source>
        <translation>la jerarquía de nodos tiene un ciclo</translation>
    </message>
    <message>
        <source>the scene lists a node %1 that does not exist</source>
        <translation>la escena enumera un nodo %1 que no existe</translation>
    </message>
    <message>
        <source>its Marionette data has an unknown format</source>
        <translation>sus datos de Marionette tienen un formato desconocido</translation>
    </message>
    <message>
        <source>its Marionette data has no valid version</source>
        <translation>sus datos de Marionette no tienen una versión válida</translation>
    </message>
    <message>
        <source>the Marionette data was written by a newer version; what this version understands was read</source>
        <translation>los datos de Marionette los escribió una versión más reciente; se ha leído lo que esta versión entiende</translation>
    </message>
    <message>
        <source>its Marionette project block is damaged</source>
        <translation>su bloque de proyecto de Marionette está dañado</translation>
    </message>
    <message>
        <source>its Marionette joint data is damaged</source>
        <translation>sus datos de articulaciones de Marionette están dañados</translation>
    </message>
    <message>
        <source>its Marionette material data is damaged</source>
        <translation>sus datos de materiales de Marionette están dañados</translation>
    </message>
    <message>
        <source>its Marionette animation data is damaged</source>
        <translation>sus datos de animación de Marionette están dañados</translation>
    </message>
    <message>
        <source>its Marionette mesh data is damaged</source>
        <translation>sus datos de malla de Marionette están dañados</translation>
    </message>
    <message>
        <source>buffer view %1 does not have the size its project data says</source>
        <translation>la vista de búfer %1 no tiene el tamaño que indican sus datos de proyecto</translation>
    </message>
    <message>
        <source>its mesh has %1 primitives where the project data has %2</source>
        <translation>su malla tiene %1 primitivas donde los datos de proyecto tienen %2</translation>
    </message>
    <message>
        <source>its project data has impossible counts</source>
        <translation>sus datos de proyecto tienen recuentos imposibles</translation>
    </message>
    <message>
        <source>its project data lists more joints than the file has nodes</source>
        <translation>sus datos de proyecto enumeran más articulaciones que nodos tiene el archivo</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has no project data</source>
        <translation>la articulación &apos;%1&apos; no tiene datos de proyecto</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has invalid project data</source>
        <translation>la articulación &apos;%1&apos; tiene datos de proyecto no válidos</translation>
    </message>
    <message>
        <source>its project skeleton: %1</source>
        <translation>su esqueleto de proyecto: %1</translation>
    </message>
    <message>
        <source>primitive %1 does not match the project data</source>
        <translation>la primitiva %1 no coincide con los datos de proyecto</translation>
    </message>
    <message>
        <source>primitive %1 has an index out of range</source>
        <translation>la primitiva %1 tiene un índice fuera de rango</translation>
    </message>
    <message>
        <source>its mesh does not match the project data</source>
        <translation>su malla no coincide con los datos de proyecto</translation>
    </message>
    <message>
        <source>its loose vertices do not match the project data</source>
        <translation>sus vértices sueltos no coinciden con los datos de proyecto</translation>
    </message>
    <message>
        <source>some vertices of the project are not in the file</source>
        <translation>algunos vértices del proyecto no están en el archivo</translation>
    </message>
    <message>
        <source>its normal data does not match the project data</source>
        <translation>sus datos de normales no coinciden con los datos de proyecto</translation>
    </message>
    <message>
        <source>its animation keys do not match the project data</source>
        <translation>sus claves de animación no coinciden con los datos de proyecto</translation>
    </message>
    <message numerus="yes">
        <source>%n triangle(s) share edges or corners in a way a manifold mesh cannot; they were kept with their own copies of the corners</source>
        <translation>
            <numerusform>%n triángulo comparte aristas o esquinas de un modo que una malla variedad no admite; se conservó con sus propias copias de las esquinas</numerusform>
            <numerusform>%n triángulos comparten aristas o esquinas de un modo que una malla variedad no admite; se conservaron con sus propias copias de las esquinas</numerusform>
        </translation>
    </message>
    <message>
        <source>the file is truncated: %1 bytes, a GLB header needs 20</source>
        <translation>el archivo está truncado: %1 bytes; una cabecera GLB necesita 20</translation>
    </message>
    <message>
        <source>GLB version %1; only glTF 2.0 is supported</source>
        <translation>GLB versión %1; solo se admite glTF 2.0</translation>
    </message>
    <message>
        <source>the file is truncated: its header says %1 bytes, it has %2</source>
        <translation>el archivo está truncado: su cabecera indica %1 bytes y tiene %2</translation>
    </message>
    <message>
        <source>the GLB&apos;s first chunk is not a JSON chunk that fits in the file</source>
        <translation>el primer fragmento del GLB no es un fragmento JSON que quepa en el archivo</translation>
    </message>
    <message>
        <source>the GLB&apos;s binary chunk is truncated</source>
        <translation>el fragmento binario del GLB está truncado</translation>
    </message>
    <message>
        <source>the file is truncated: its binary chunk needs %1 bytes, %2 are there</source>
        <translation>el archivo está truncado: su fragmento binario necesita %1 bytes y hay %2</translation>
    </message>
    <message>
        <source>the file is larger than 2 GB</source>
        <translation>el archivo ocupa más de 2 GB</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>el archivo está vacío</translation>
    </message>
    <message>
        <source>its JSON is nested more than %1 levels deep</source>
        <translation>su JSON está anidado a más de %1 niveles de profundidad</translation>
    </message>
    <message>
        <source>the buffer file &apos;%1&apos; it refers to is missing or cannot be read</source>
        <translation>el archivo de búfer &apos;%1&apos; al que hace referencia falta o no se puede leer</translation>
    </message>
    <message>
        <source>not a valid glTF 2.0 file: %1</source>
        <translation>no es un archivo glTF 2.0 válido: %1</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>error desconocido</translation>
    </message>
    <message>
        <source>%1 vertices: an MS3D file holds at most %2; save the project as glTF</source>
        <translation>%1 vértices: un archivo MS3D admite como mucho %2; guarde el proyecto como glTF</translation>
    </message>
    <message>
        <source>%1 triangles: an MS3D file holds at most %2; save the project as glTF</source>
        <translation>%1 triángulos: un archivo MS3D admite como mucho %2; guarde el proyecto como glTF</translation>
    </message>
    <message>
        <source>%1 joints: an MS3D file holds at most %2</source>
        <translation>%1 articulaciones: un archivo MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 groups: an MS3D file holds at most %2</source>
        <translation>%1 grupos: un archivo MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 materials: an MS3D file holds at most %2</source>
        <translation>%1 materiales: un archivo MS3D admite como mucho %2</translation>
    </message>
    <message numerus="yes">
        <source>%n name(s) longer than 31 characters or not Latin-1, which MS3D cannot hold (first: &apos;%1&apos;)</source>
        <translation>
            <numerusform>%n nombre de más de 31 caracteres o no Latin-1, que MS3D no puede guardar (el primero: &apos;%1&apos;)</numerusform>
            <numerusform>%n nombres de más de 31 caracteres o no Latin-1, que MS3D no puede guardar (el primero: &apos;%1&apos;)</numerusform>
        </translation>
    </message>
    <message>
        <source>the Marionette project data in the file was not used (%1); it was read as a plain glTF</source>
        <translation>no se han usado los datos de proyecto de Marionette del archivo (%1); se ha leído como un glTF normal</translation>
    </message>
    <message>
        <source>index %1 (at %2) is out of range: the primitive has %3 vertices</source>
        <translation>el índice %1 (en %2) está fuera de rango: la primitiva tiene %3 vértices</translation>
    </message>
    <message>
        <source>JOINTS_%1/WEIGHTS_%1 do not have one entry per vertex</source>
        <translation>JOINTS_%1/WEIGHTS_%1 no tienen una entrada por vértice</translation>
    </message>
    <message>
        <source>vertex %1 names joint %2; the skin has %3</source>
        <translation>el vértice %1 nombra la articulación %2; la piel tiene %3</translation>
    </message>
    <message>
        <source>its attributes do not all have %1 vertices</source>
        <translation>no todos sus atributos tienen %1 vértices</translation>
    </message>
    <message>
        <source>more than %1 triangles</source>
        <translation>más de %1 triángulos</translation>
    </message>
    <message>
        <source>material &apos;%1&apos;: its embedded texture is not kept (a project refers to texture files)</source>
        <translation>material &apos;%1&apos;: no se conserva su textura incrustada (un proyecto hace referencia a archivos de textura)</translation>
    </message>
    <message>
        <source>node %1 uses mesh %2, which does not exist</source>
        <translation>el nodo %1 usa la malla %2, que no existe</translation>
    </message>
    <message>
        <source>node %1 uses skin %2, which does not exist</source>
        <translation>el nodo %1 usa la piel %2, que no existe</translation>
    </message>
    <message>
        <source>mesh %1, primitive %2: %3</source>
        <translation>malla %1, primitiva %2: %3</translation>
    </message>
    <message numerus="yes">
        <source>%n primitive(s) of points or lines, or without positions, were skipped</source>
        <translation>
            <numerusform>se ha omitido %n primitiva de puntos o líneas, o sin posiciones</numerusform>
            <numerusform>se han omitido %n primitivas de puntos o líneas, o sin posiciones</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices had more than 4 joint influences; the 4 strongest were kept and renormalised</source>
        <translation>
            <numerusform>%n vértice tenía más de 4 influencias de articulación; se conservaron las 4 más fuertes y se renormalizaron</numerusform>
            <numerusform>%n vértices tenían más de 4 influencias de articulación; se conservaron las 4 más fuertes y se renormalizaron</numerusform>
        </translation>
    </message>
    <message>
        <source>its skeleton: %1</source>
        <translation>su esqueleto: %1</translation>
    </message>
    <message>
        <source>only the first of %1 animations was read</source>
        <translation>solo se ha leído la primera de %1 animaciones</translation>
    </message>
    <message>
        <source>an animation channel was skipped: %1</source>
        <translation>se ha omitido un canal de animación: %1</translation>
    </message>
    <message>
        <source>an animation channel was skipped: its input and output counts differ</source>
        <translation>se ha omitido un canal de animación: sus recuentos de entrada y salida son distintos</translation>
    </message>
    <message numerus="yes">
        <source>%n animation channel(s) not on a joint&apos;s rotation or translation were ignored</source>
        <translation>
            <numerusform>se ha ignorado %n canal de animación que no es de rotación ni de traslación de una articulación</numerusform>
            <numerusform>se han ignorado %n canales de animación que no son de rotación ni de traslación de una articulación</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n animation channel(s) with step or cubic interpolation were read as linear keys</source>
        <translation>
            <numerusform>%n canal de animación con interpolación escalonada o cúbica se ha leído como claves lineales</numerusform>
            <numerusform>%n canales de animación con interpolación escalonada o cúbica se han leído como claves lineales</numerusform>
        </translation>
    </message>
    <message>
        <source>skin %1 lists node %2, which does not exist</source>
        <translation>la piel %1 enumera el nodo %2, que no existe</translation>
    </message>
    <message>
        <source>skin %1 lists node %2 twice</source>
        <translation>la piel %1 enumera dos veces el nodo %2</translation>
    </message>
    <message>
        <source>skin %1: %2</source>
        <translation>piel %1: %2</translation>
    </message>
    <message>
        <source>skin %1 has fewer inverse bind matrices than joints</source>
        <translation>la piel %1 tiene menos matrices de enlace inversas que articulaciones</translation>
    </message>
    <message>
        <source>skin %1: inverse bind matrix %2 cannot be inverted</source>
        <translation>piel %1: la matriz de enlace inversa %2 no se puede invertir</translation>
    </message>
    <message>
        <source>skin %1 has joints outside the node hierarchy</source>
        <translation>la piel %1 tiene articulaciones fuera de la jerarquía de nodos</translation>
    </message>
    <message>
        <source>material &apos;%1&apos;: texture &apos;%2&apos; not found; written without it</source>
        <translation>material &apos;%1&apos;: no se ha encontrado la textura &apos;%2&apos;; se ha escrito sin ella</translation>
    </message>
    <message>
        <source>material &apos;%1&apos;: texture &apos;%2&apos; cannot be read; written without it</source>
        <translation>material &apos;%1&apos;: la textura &apos;%2&apos; no se puede leer; se ha escrito sin ella</translation>
    </message>
    <message>
        <source>material &apos;%1&apos;: texture &apos;%2&apos; is not an image Qt can read; written without it</source>
        <translation>material &apos;%1&apos;: la textura &apos;%2&apos; no es una imagen que Qt pueda leer; se ha escrito sin ella</translation>
    </message>
    <message>
        <source>material &apos;%1&apos;: texture &apos;%2&apos; converted to PNG (glTF allows only PNG and JPEG)</source>
        <translation>material &apos;%1&apos;: la textura &apos;%2&apos; se ha convertido a PNG (glTF solo admite PNG y JPEG)</translation>
    </message>
    <message numerus="yes">
        <source>%n animation key(s) with repeated, negative or invalid times are not in the glTF animation (the project data keeps them)</source>
        <translation>
            <numerusform>%n clave de animación con tiempos repetidos, negativos o no válidos no está en la animación glTF (los datos de proyecto la conservan)</numerusform>
            <numerusform>%n claves de animación con tiempos repetidos, negativos o no válidos no están en la animación glTF (los datos de proyecto las conservan)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices have weights that do not sum to 1 or name a missing joint; glTF readers see them normalised (the project keeps them)</source>
        <translation>
            <numerusform>%n vértice tiene pesos que no suman 1 o que nombran una articulación que falta; los lectores de glTF lo ven normalizado (el proyecto lo conserva)</numerusform>
            <numerusform>%n vértices tienen pesos que no suman 1 o que nombran una articulación que falta; los lectores de glTF los ven normalizados (el proyecto los conserva)</numerusform>
        </translation>
    </message>
    <message>
        <source>the glTF data could not be serialised</source>
        <translation>no se han podido serializar los datos glTF</translation>
    </message>
    <message>
        <source>the model is too large for a .glb file (4 GB)</source>
        <translation>el modelo es demasiado grande para un archivo .glb (4 GB)</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; lies beyond the range of 32-bit floats</source>
        <translation>la articulación &apos;%1&apos; queda fuera del rango de los números de coma flotante de 32 bits</translation>
    </message>
</context>
<context>
    <name>HanimTemplate</name>
    <message>
        <source>H-Anim LOA 1 (18 joints)</source>
        <translation>H-Anim LOA 1 (18 articulaciones)</translation>
    </message>
    <message>
        <source>H-Anim LOA 2 (71 joints)</source>
        <translation>H-Anim LOA 2 (71 articulaciones)</translation>
    </message>
    <message>
        <source>H-Anim LOA 3 (94 joints)</source>
        <translation>H-Anim LOA 3 (94 articulaciones)</translation>
    </message>
    <message>
        <source>Seed paper (14 joints)</source>
        <translation>Artículo de partida (14 articulaciones)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>joint %1: %2</source>
        <translation>articulación %1: %2</translation>
    </message>
    <message>
        <source>joint %1 (&quot;%2&quot;): %3</source>
        <translation>articulación %1 (&quot;%2&quot;): %3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is missing</source>
        <translation>falta &quot;%1&quot;</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a string</source>
        <translation>&quot;%1&quot; debe ser una cadena</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be an array of 3 numbers</source>
        <translation>&quot;%1&quot; debe ser una matriz de 3 números</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be an array of 3 finite numbers</source>
        <translation>&quot;%1&quot; debe ser una matriz de 3 números finitos</translation>
    </message>
    <message>
        <source>&quot;%1&quot; value %2 is out of range (|value| &gt; %3 m)</source>
        <translation>el valor %2 de &quot;%1&quot; está fuera de rango (|valor| &gt; %3 m)</translation>
    </message>
    <message>
        <source>limit &quot;%1&quot; must be [min, max] in degrees</source>
        <translation>el límite &quot;%1&quot; debe ser [mín, máx] en grados</translation>
    </message>
    <message>
        <source>limit &quot;%1&quot; must hold two finite numbers</source>
        <translation>el límite &quot;%1&quot; debe contener dos números finitos</translation>
    </message>
    <message>
        <source>limit &quot;%1&quot; is not finite</source>
        <translation>el límite &quot;%1&quot; no es finito</translation>
    </message>
    <message>
        <source>limit &quot;%1&quot; [%2, %3] is beyond ±360 degrees</source>
        <translation>el límite &quot;%1&quot; [%2, %3] supera ±360 grados</translation>
    </message>
    <message>
        <source>limit &quot;%1&quot;: min %2 is greater than max %3</source>
        <translation>límite &quot;%1&quot;: el mínimo %2 es mayor que el máximo %3</translation>
    </message>
    <message>
        <source>&quot;limits_deg&quot; must be an object</source>
        <translation>&quot;limits_deg&quot; debe ser un objeto</translation>
    </message>
    <message>
        <source>&quot;limits_deg&quot; key &quot;%1&quot; does not apply to a %2 joint</source>
        <translation>la clave &quot;%1&quot; de &quot;limits_deg&quot; no se aplica a una articulación %2</translation>
    </message>
    <message>
        <source>must be an object</source>
        <translation>debe ser un objeto</translation>
    </message>
    <message>
        <source>&quot;name&quot; must have 1 to 64 characters</source>
        <translation>&quot;name&quot; debe tener de 1 a 64 caracteres</translation>
    </message>
    <message>
        <source>&quot;aliases&quot; must be an array of strings</source>
        <translation>&quot;aliases&quot; debe ser una matriz de cadenas</translation>
    </message>
    <message>
        <source>unknown joint type &quot;%1&quot; (expected ball, hinge or fixed)</source>
        <translation>tipo de articulación desconocido &quot;%1&quot; (se espera ball, hinge o fixed)</translation>
    </message>
    <message>
        <source>hinge &quot;axis&quot; must not be zero</source>
        <translation>el &quot;axis&quot; de la bisagra no puede ser cero</translation>
    </message>
    <message>
        <source>&quot;axis&quot; is only allowed on a hinge joint</source>
        <translation>&quot;axis&quot; solo se permite en una articulación de bisagra</translation>
    </message>
    <message>
        <source>a fixed joint cannot have limits</source>
        <translation>una articulación fija no puede tener límites</translation>
    </message>
    <message>
        <source>duplicate name (first used by joint %1)</source>
        <translation>nombre repetido (lo usa primero la articulación %1)</translation>
    </message>
    <message>
        <source>unknown parent &quot;%1&quot;</source>
        <translation>padre desconocido &quot;%1&quot;</translation>
    </message>
    <message>
        <source>is its own parent</source>
        <translation>es su propio padre</translation>
    </message>
    <message>
        <source>is part of a parent cycle</source>
        <translation>forma parte de un ciclo de padres</translation>
    </message>
    <message>
        <source>a template needs exactly one root joint, found %1</source>
        <translation>una plantilla necesita exactamente una articulación raíz; se encontraron %1</translation>
    </message>
    <message>
        <source>&quot;sites&quot; must be an array</source>
        <translation>&quot;sites&quot; debe ser una matriz</translation>
    </message>
    <message>
        <source>too many sites (%1, at most %2)</source>
        <translation>demasiados puntos (%1, como mucho %2)</translation>
    </message>
    <message>
        <source>site %1: must be an object</source>
        <translation>punto %1: debe ser un objeto</translation>
    </message>
    <message>
        <source>site %1: %2</source>
        <translation>punto %1: %2</translation>
    </message>
    <message>
        <source>site %1 (&quot;%2&quot;): unknown joint &quot;%3&quot;</source>
        <translation>punto %1 (&quot;%2&quot;): articulación desconocida &quot;%3&quot;</translation>
    </message>
    <message>
        <source>not valid JSON at byte %1: %2</source>
        <translation>JSON no válido en el byte %1: %2</translation>
    </message>
    <message>
        <source>the top level must be a JSON object</source>
        <translation>el nivel superior debe ser un objeto JSON</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;%1&quot;</source>
        <translation>&quot;format&quot; debe ser &quot;%1&quot;</translation>
    </message>
    <message>
        <source>unsupported &quot;version&quot; (this program reads version %1)</source>
        <translation>&quot;version&quot; no admitida (este programa lee la versión %1)</translation>
    </message>
    <message>
        <source>&quot;id&quot; must not be empty</source>
        <translation>&quot;id&quot; no puede estar vacío</translation>
    </message>
    <message>
        <source>&quot;loa&quot; must be an integer from 0 to 4 or null</source>
        <translation>&quot;loa&quot; debe ser un entero de 0 a 4 o null</translation>
    </message>
    <message>
        <source>&quot;height_m&quot; must be a positive number of metres</source>
        <translation>&quot;height_m&quot; debe ser un número positivo de metros</translation>
    </message>
    <message>
        <source>&quot;joints&quot; must be a non-empty array</source>
        <translation>&quot;joints&quot; debe ser una matriz no vacía</translation>
    </message>
    <message>
        <source>too many joints (%1, at most %2)</source>
        <translation>demasiadas articulaciones (%1, como mucho %2)</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1: no se puede abrir: %2</translation>
    </message>
    <message>
        <source>%1: file too large for a template (%2 bytes)</source>
        <translation>%1: archivo demasiado grande para una plantilla (%2 bytes)</translation>
    </message>
    <message>
        <source>unknown H-Anim template &quot;%1&quot;</source>
        <translation>plantilla H-Anim desconocida &quot;%1&quot;</translation>
    </message>
    <message>
        <source>%1: &quot;id&quot; is &quot;%2&quot;, expected &quot;%3&quot;</source>
        <translation>%1: &quot;id&quot; es &quot;%2&quot;; se esperaba &quot;%3&quot;</translation>
    </message>
</context>
<context>
    <name>IkCommand</name>
    <message>
        <source>marionette-cli ik: inverse kinematics. Moves a joint to a target point by turning the joints above it within their limits (damped least squares, CCD as a fallback) and prints the pose.</source>
        <translation>marionette-cli ik: cinemática inversa. Lleva una articulación a un punto objetivo girando las articulaciones que tiene por encima dentro de sus límites (mínimos cuadrados amortiguados, con CCD como alternativa) e imprime la pose.</translation>
    </message>
    <message>
        <source>Skeleton (SKEL.json) or rigged model (.ms3d).</source>
        <translation>Esqueleto (SKEL.json) o modelo con esqueleto (.ms3d).</translation>
    </message>
    <message>
        <source>Joint that should reach the target.</source>
        <translation>Articulación que debe alcanzar el objetivo.</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>articulación</translation>
    </message>
    <message>
        <source>Target point X Y Z in model units (metres for JSON).</source>
        <translation>Punto objetivo X Y Z en unidades del modelo (metros para JSON).</translation>
    </message>
    <message>
        <source>x y z</source>
        <translation>x y z</translation>
    </message>
    <message>
        <source>Number of joints above the effector that may move (default: up to the first pinned joint or the root).</source>
        <translation>Número de articulaciones por encima del efector que se pueden mover (por defecto: hasta la primera articulación fijada o la raíz).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Joint that must stay where it is (repeat, or separate with commas).</source>
        <translation>Articulación que debe quedarse donde está (repítalo o sepárelas con comas).</translation>
    </message>
    <message>
        <source>Start pose (POSE.json, degrees); default: rest.</source>
        <translation>Pose inicial (POSE.json, grados); por defecto: reposo.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>Most solver iterations (default 500).</source>
        <translation>Número máximo de iteraciones del resolvedor (por defecto 500).</translation>
    </message>
    <message>
        <source>marionette-cli ik IN --effector J --target X Y Z [--chain N] [--pin J…] [--pose POSE.json]</source>
        <translation>marionette-cli ik IN --effector J --target X Y Z [--chain N] [--pin J…] [--pose POSE.json]</translation>
    </message>
    <message>
        <source>--effector and --target are required</source>
        <translation>--effector y --target son obligatorios</translation>
    </message>
    <message>
        <source>--target must be three finite numbers</source>
        <translation>--target deben ser tres números finitos</translation>
    </message>
    <message>
        <source>--chain must be a whole number of 1 or more</source>
        <translation>--chain debe ser un número entero de 1 o más</translation>
    </message>
    <message>
        <source>--iterations must be a whole number of 1 or more</source>
        <translation>--iterations debe ser un número entero de 1 o más</translation>
    </message>
    <message>
        <source>no joint &apos;%1&apos;</source>
        <translation>no existe la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the effector &apos;%1&apos; cannot be pinned</source>
        <translation>el efector &apos;%1&apos; no se puede fijar</translation>
    </message>
    <message>
        <source>no joint can move &apos;%1&apos; without moving a pinned joint</source>
        <translation>ninguna articulación puede mover &apos;%1&apos; sin mover una articulación fijada</translation>
    </message>
    <message>
        <source>marionette-cli: note: %1: the target was not reached (out of reach, or blocked by the limits or pins); the closest pose found is %2 away</source>
        <translation>marionette-cli: nota: %1: no se ha alcanzado el objetivo (fuera de alcance o bloqueado por los límites o las fijaciones); la pose más cercana encontrada está a %2</translation>
    </message>
</context>
<context>
    <name>IkDrag</name>
    <message>
        <source>The joint to drag does not exist.</source>
        <translation>La articulación que arrastrar no existe.</translation>
    </message>
    <message>
        <source>%1 is a root: nothing above it can move it.</source>
        <translation>%1 es una raíz: nada por encima de ella puede moverla.</translation>
    </message>
    <message>
        <source>The skeleton cannot be solved: %1</source>
        <translation>No se puede resolver el esqueleto: %1</translation>
    </message>
    <message>
        <source>Nothing above %1 may move (a pinned joint or the chain length).</source>
        <translation>Nada por encima de %1 se puede mover (una articulación fijada o la longitud de la cadena).</translation>
    </message>
</context>
<context>
    <name>InfoCommand</name>
    <message>
        <source>no such file</source>
        <translation>no existe el archivo</translation>
    </message>
    <message>
        <source>%1: %2 (version %3)</source>
        <translation>%1: %2 (versión %3)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>  vertices %1, triangles %2, groups %3, materials %4, joints %5</source>
        <translation>  vértices %1, triángulos %2, grupos %3, materiales %4, articulaciones %5</translation>
    </message>
    <message>
        <source>  keys: %1 rotation, %2 position</source>
        <translation>  claves: %1 de rotación, %2 de posición</translation>
    </message>
    <message>
        <source>  vertices by influence count: 0: %1, 1: %2, 2: %3, 3: %4, 4: %5</source>
        <translation>  vértices por número de influencias: 0: %1, 1: %2, 2: %3, 3: %4, 4: %5</translation>
    </message>
    <message>
        <source>  comments: %1 group, %2 material, %3 joint, %4 model</source>
        <translation>  comentarios: %1 de grupo, %2 de material, %3 de articulación, %4 de modelo</translation>
    </message>
    <message>
        <source>  vertex extra sub-version: %1</source>
        <translation>  subversión de los datos extra de vértices: %1</translation>
    </message>
    <message>
        <source>  vertex extra: none</source>
        <translation>  datos extra de vértices: ninguno</translation>
    </message>
    <message>
        <source>  Marionette data: none</source>
        <translation>  datos de Marionette: ninguno</translation>
    </message>
    <message>
        <source>  Marionette data: version %1, template %2, %3 joints (%4 with limits, %5 with H-Anim names), %6 reference images</source>
        <translation>  datos de Marionette: versión %1, plantilla %2, %3 articulaciones (%4 con límites, %5 con nombres H-Anim), %6 imágenes de referencia</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>marionette-cli info: what a model file holds (counts, skin influences, MS3D comments and extensions, Marionette data).</source>
        <translation>marionette-cli info: qué contiene un archivo de modelo (recuentos, influencias de piel, comentarios y extensiones de MS3D, datos de Marionette).</translation>
    </message>
    <message>
        <source>Model file (%1).</source>
        <translation>Archivo de modelo (%1).</translation>
    </message>
    <message>
        <source>Print one JSON object instead of text.</source>
        <translation>Imprime un único objeto JSON en lugar de texto.</translation>
    </message>
    <message>
        <source>marionette-cli info FILE [--json]</source>
        <translation>marionette-cli info FILE [--json]</translation>
    </message>
</context>
<context>
    <name>IoError</name>
    <message>
        <source>at byte %1</source>
        <translation>en el byte %1</translation>
    </message>
    <message>
        <source>%1 at byte %2</source>
        <translation>%1 en el byte %2</translation>
    </message>
</context>
<context>
    <name>JsonFile</name>
    <message>
        <source>no such file</source>
        <translation>no existe el archivo</translation>
    </message>
    <message>
        <source>malformed JSON at byte %1: %2</source>
        <translation>JSON mal formado en el byte %1: %2</translation>
    </message>
    <message>
        <source>cannot create the file: %1</source>
        <translation>no se puede crear el archivo: %1</translation>
    </message>
    <message>
        <source>writing failed: %1</source>
        <translation>falló la escritura: %1</translation>
    </message>
</context>
<context>
    <name>LimitPresets</name>
    <message>
        <source>%1: the preset&apos;s %2 limits do not fit this %3 joint; kept as it was</source>
        <translation>%1: los límites %2 del preajuste no encajan con esta articulación %3; se ha dejado como estaba</translation>
    </message>
    <message>
        <source>%1 and %2 are different joint types; not mirrored</source>
        <translation>%1 y %2 son tipos de articulación distintos; no se han reflejado</translation>
    </message>
    <message>
        <source>%1 and %2 have hinge axes that are not mirror images; not mirrored</source>
        <translation>%1 y %2 tienen ejes de bisagra que no son simétricos; no se han reflejado</translation>
    </message>
</context>
<context>
    <name>MarionetteBlock</name>
    <message>
        <source>joint &apos;%1&apos;: unknown joint type</source>
        <translation>articulación &apos;%1&apos;: tipo de articulación desconocido</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: a vector is missing or not three finite numbers</source>
        <translation>articulación &apos;%1&apos;: falta un vector o no son tres números finitos</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: %2</source>
        <translation>articulación &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>reference image &apos;%1&apos;: its placement is damaged</source>
        <translation>imagen de referencia &apos;%1&apos;: su colocación está dañada</translation>
    </message>
    <message>
        <source>reference image &apos;%1&apos; (%2 view): its image data is missing or damaged</source>
        <translation>imagen de referencia &apos;%1&apos; (vista %2): sus datos de imagen faltan o están dañados</translation>
    </message>
    <message>
        <source>the Marionette data block is damaged (no content); only the MilkShape data was read</source>
        <translation>el bloque de datos de Marionette está dañado (sin contenido); solo se leyeron los datos de MilkShape</translation>
    </message>
    <message>
        <source>the Marionette data block is damaged (%1); only the MilkShape data was read</source>
        <translation>el bloque de datos de Marionette está dañado (%1); solo se leyeron los datos de MilkShape</translation>
    </message>
    <message>
        <source>the Marionette data block has no valid version; only the MilkShape data was read</source>
        <translation>el bloque de datos de Marionette no tiene una versión válida; solo se leyeron los datos de MilkShape</translation>
    </message>
    <message>
        <source>the Marionette data block was written by a newer version (%1); what this version understands was read</source>
        <translation>el bloque de datos de Marionette lo escribió una versión más reciente (%1); se leyó lo que esta versión entiende</translation>
    </message>
    <message>
        <source>the Marionette data block has invalid units; 1 unit per metre assumed</source>
        <translation>el bloque de datos de Marionette tiene unidades no válidas; se supone 1 unidad por metro</translation>
    </message>
    <message>
        <source>Marionette data of %1 ignored</source>
        <translation>datos de Marionette de %1 descartados</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: the limits are not three [min, max] pairs with valid locks and swing-twist values</source>
        <translation>articulación &apos;%1&apos;: los límites no son tres pares [min, max] con bloqueos y valores de swing-twist válidos</translation>
    </message>
    <message>
        <source>named pose &apos;%1&apos; ignored: it needs a unique name and a frame of 1 or more</source>
        <translation>pose con nombre &apos;%1&apos; descartada: necesita un nombre único y un fotograma de 1 o más</translation>
    </message>
</context>
<context>
    <name>ModelFiles</name>
    <message>
        <source>no such file</source>
        <translation>no existe el archivo</translation>
    </message>
    <message>
        <source>cannot write files of type &apos;.%1&apos; (supported: %2)</source>
        <translation>no se pueden escribir archivos de tipo &apos;.%1&apos; (admitidos: %2)</translation>
    </message>
    <message numerus="yes">
        <source>the rig (%n joints)</source>
        <translation>
            <numerusform>el esqueleto (%n articulación)</numerusform>
            <numerusform>el esqueleto (%n articulaciones)</numerusform>
        </translation>
    </message>
    <message>
        <source>the skin weights</source>
        <translation>los pesos de piel</translation>
    </message>
    <message numerus="yes">
        <source>the animation (%n keys)</source>
        <translation>
            <numerusform>la animación (%n clave)</numerusform>
            <numerusform>la animación (%n claves)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>the reference images (%n)</source>
        <translation>
            <numerusform>la imagen de referencia (%n)</numerusform>
            <numerusform>las imágenes de referencia (%n)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 files hold only the mesh; not written: %2</source>
        <translation>los archivos %1 solo contienen la malla; no se han escrito: %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>the file has no rig (no joints)</source>
        <translation>el archivo no tiene esqueleto (no hay articulaciones)</translation>
    </message>
    <message numerus="yes">
        <source>the mesh (%n triangles)</source>
        <translation>
            <numerusform>la malla (%n triángulo)</numerusform>
            <numerusform>la malla (%n triángulos)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 files do not hold everything; not written: %2</source>
        <translation>los archivos %1 no lo contienen todo; no se ha escrito: %2</translation>
    </message>
</context>
<context>
    <name>Modelling</name>
    <message>
        <source>The group does not exist.</source>
        <translation>El grupo no existe.</translation>
    </message>
    <message>
        <source>The comment contains &apos;%1&apos;, which MS3D files cannot store (they hold Latin-1 characters only).</source>
        <translation>El comentario contiene &apos;%1&apos;, que los archivos MS3D no pueden guardar (solo admiten caracteres Latin-1).</translation>
    </message>
    <message>
        <source>Select the faces for the new group first.</source>
        <translation>Seleccione antes las caras del nuevo grupo.</translation>
    </message>
    <message>
        <source>Regroup</source>
        <translation>Reagrupado</translation>
    </message>
    <message numerus="yes">
        <source>Regroup %n face(s)</source>
        <translation>
            <numerusform>Reagrupar %n cara</numerusform>
            <numerusform>Reagrupar %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>The group &apos;%1&apos; has no faces to split.</source>
        <translation>El grupo &apos;%1&apos; no tiene caras que dividir.</translation>
    </message>
    <message>
        <source>The group &apos;%1&apos; is in one piece; select some of its faces and use Regroup to split it.</source>
        <translation>El grupo &apos;%1&apos; es de una sola pieza; seleccione algunas de sus caras y use Reagrupar para dividirlo.</translation>
    </message>
    <message numerus="yes">
        <source>Split group %1 into %n part(s)</source>
        <translation>
            <numerusform>Dividir el grupo %1 en %n parte</numerusform>
            <numerusform>Dividir el grupo %1 en %n partes</numerusform>
        </translation>
    </message>
    <message>
        <source>Duplicate group %1</source>
        <translation>Duplicar el grupo %1</translation>
    </message>
    <message>
        <source>Delete group %1</source>
        <translation>Eliminar el grupo %1</translation>
    </message>
    <message>
        <source>Rename group %1 to %2</source>
        <translation>Renombrar el grupo %1 a %2</translation>
    </message>
    <message>
        <source>Edit the comment of group %1</source>
        <translation>Editar el comentario del grupo %1</translation>
    </message>
    <message>
        <source>Hide group %1</source>
        <translation>Ocultar el grupo %1</translation>
    </message>
    <message>
        <source>Show group %1</source>
        <translation>Mostrar el grupo %1</translation>
    </message>
    <message>
        <source>The material does not exist.</source>
        <translation>El material no existe.</translation>
    </message>
    <message>
        <source>Remove the material of group %1</source>
        <translation>Quitar el material del grupo %1</translation>
    </message>
    <message>
        <source>Give group %1 material %2</source>
        <translation>Asignar al grupo %1 el material %2</translation>
    </message>
    <message>
        <source>The alpha map path &apos;%1&apos; contains &apos;%2&apos;, which MS3D files cannot store (Latin-1 only). Rename the file or its folder.</source>
        <translation>La ruta del mapa alfa &apos;%1&apos; contiene &apos;%2&apos;, que los archivos MS3D no pueden guardar (solo Latin-1). Cambie el nombre del archivo o de su carpeta.</translation>
    </message>
    <message>
        <source>The texture path &apos;%1&apos; contains &apos;%2&apos;, which MS3D files cannot store (Latin-1 only). Rename the file or its folder.</source>
        <translation>La ruta de la textura &apos;%1&apos; contiene &apos;%2&apos;, que los archivos MS3D no pueden guardar (solo Latin-1). Cambie el nombre del archivo o de su carpeta.</translation>
    </message>
    <message>
        <source>The alpha map path &apos;%1&apos; has %2 characters; MS3D files hold at most %3. Put the image next to the project or in its textures folder.</source>
        <translation>La ruta del mapa alfa &apos;%1&apos; tiene %2 caracteres; los archivos MS3D admiten como mucho %3. Ponga la imagen junto al proyecto o en su carpeta de texturas.</translation>
    </message>
    <message>
        <source>The texture path &apos;%1&apos; has %2 characters; MS3D files hold at most %3. Put the image next to the project or in its textures folder.</source>
        <translation>La ruta de la textura &apos;%1&apos; tiene %2 caracteres; los archivos MS3D admiten como mucho %3. Ponga la imagen junto al proyecto o en su carpeta de texturas.</translation>
    </message>
    <message>
        <source>The ambient colour</source>
        <translation>El color ambiente</translation>
    </message>
    <message>
        <source>The diffuse colour</source>
        <translation>El color difuso</translation>
    </message>
    <message>
        <source>The specular colour</source>
        <translation>El color especular</translation>
    </message>
    <message>
        <source>The emissive colour</source>
        <translation>El color emisivo</translation>
    </message>
    <message>
        <source>%1 has a component outside 0 to 1.</source>
        <translation>%1 tiene una componente fuera del intervalo de 0 a 1.</translation>
    </message>
    <message>
        <source>The shininess must be between 0 and 128.</source>
        <translation>El brillo debe estar entre 0 y 128.</translation>
    </message>
    <message>
        <source>The transparency (opacity, 1 = opaque) must be between 0 and 1.</source>
        <translation>La transparencia (opacidad, 1 = opaco) debe estar entre 0 y 1.</translation>
    </message>
    <message>
        <source>MS3D files hold at most %1 materials.</source>
        <translation>Los archivos MS3D admiten como mucho %1 materiales.</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Material</translation>
    </message>
    <message>
        <source>Add material %1</source>
        <translation>Añadir el material %1</translation>
    </message>
    <message>
        <source>Delete material %1</source>
        <translation>Eliminar el material %1</translation>
    </message>
    <message>
        <source>Rename material %1 to %2</source>
        <translation>Renombrar el material %1 a %2</translation>
    </message>
    <message>
        <source>Edit material %1</source>
        <translation>Editar el material %1</translation>
    </message>
    <message>
        <source>The position of the vertex is not a finite number.</source>
        <translation>La posición del vértice no es un número finito.</translation>
    </message>
    <message>
        <source>Add vertex</source>
        <translation>Añadir vértice</translation>
    </message>
    <message>
        <source>A triangle needs three existing vertices.</source>
        <translation>Un triángulo necesita tres vértices existentes.</translation>
    </message>
    <message>
        <source>A triangle needs three different vertices; pick three distinct ones.</source>
        <translation>Un triángulo necesita tres vértices diferentes; elija tres distintos.</translation>
    </message>
    <message>
        <source>The view direction is not a valid direction.</source>
        <translation>La dirección de la vista no es una dirección válida.</translation>
    </message>
    <message>
        <source>The group for the triangle does not exist.</source>
        <translation>El grupo del triángulo no existe.</translation>
    </message>
    <message>
        <source>The three vertices lie on one line, so they make no triangle; move one of them first.</source>
        <translation>Los tres vértices están en una misma línea, así que no forman un triángulo; mueva antes uno de ellos.</translation>
    </message>
    <message>
        <source>The triangle is seen edge-on in this view; pick its vertices in a view that shows it.</source>
        <translation>En esta vista el triángulo se ve de canto; elija sus vértices en una vista que lo muestre.</translation>
    </message>
    <message>
        <source>These three vertices already make a triangle.</source>
        <translation>Estos tres vértices ya forman un triángulo.</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Grupo</translation>
    </message>
    <message>
        <source>Add triangle</source>
        <translation>Añadir triángulo</translation>
    </message>
    <message>
        <source>Select the faces to extrude first.</source>
        <translation>Seleccione antes las caras que extruir.</translation>
    </message>
    <message>
        <source>The extrusion distance must be a number other than zero.</source>
        <translation>La distancia de extrusión debe ser un número distinto de cero.</translation>
    </message>
    <message>
        <source>The extrusion direction is not a valid direction.</source>
        <translation>La dirección de extrusión no es una dirección válida.</translation>
    </message>
    <message>
        <source>The selected faces point in opposite directions at vertex %1; extrude them along a direction instead.</source>
        <translation>Las caras seleccionadas apuntan en direcciones opuestas en el vértice %1; extrúyalas en una dirección dada.</translation>
    </message>
    <message numerus="yes">
        <source>Extrude %n face(s)</source>
        <translation>
            <numerusform>Extruir %n cara</numerusform>
            <numerusform>Extruir %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the faces to duplicate first.</source>
        <translation>Seleccione antes las caras que duplicar.</translation>
    </message>
    <message>
        <source>The offset is not a finite number.</source>
        <translation>El desplazamiento no es un número finito.</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n face(s)</source>
        <translation>
            <numerusform>Duplicar %n cara</numerusform>
            <numerusform>Duplicar %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the faces to delete first.</source>
        <translation>Seleccione antes las caras que eliminar.</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n face(s)</source>
        <translation>
            <numerusform>Eliminar %n cara</numerusform>
            <numerusform>Eliminar %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the vertices to delete first.</source>
        <translation>Seleccione antes los vértices que eliminar.</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n vertex(es)</source>
        <translation>
            <numerusform>Eliminar %n vértice</numerusform>
            <numerusform>Eliminar %n vértices</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the faces to turn round first.</source>
        <translation>Seleccione antes las caras a las que dar la vuelta.</translation>
    </message>
    <message numerus="yes">
        <source>Reverse winding of %n face(s)</source>
        <translation>
            <numerusform>Invertir el sentido de %n cara</numerusform>
            <numerusform>Invertir el sentido de %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>Smoothing groups are numbered 1 to 32 (0 makes faces flat); %1 is none of them.</source>
        <translation>Los grupos de suavizado se numeran del 1 al 32 (0 deja las caras planas); %1 no es ninguno de ellos.</translation>
    </message>
    <message>
        <source>Select the faces to put in a smoothing group first.</source>
        <translation>Seleccione antes las caras que poner en un grupo de suavizado.</translation>
    </message>
    <message>
        <source>Set smoothing group %1</source>
        <translation>Fijar el grupo de suavizado %1</translation>
    </message>
    <message>
        <source>There are no faces to smooth.</source>
        <translation>No hay caras que suavizar.</translation>
    </message>
    <message>
        <source>Select the faces to smooth first.</source>
        <translation>Seleccione antes las caras que suavizar.</translation>
    </message>
    <message>
        <source>Smooth all</source>
        <translation>Suavizar todo</translation>
    </message>
    <message numerus="yes">
        <source>Smooth %n face(s)</source>
        <translation>
            <numerusform>Suavizar %n cara</numerusform>
            <numerusform>Suavizar %n caras</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n triangle(s) would collapse into a line or a point (the first would be triangle %1). Move their corners apart, or delete those triangles first.</source>
        <translation>
            <numerusform>%n triángulo se reduciría a una línea o a un punto (el triángulo %1). Separe sus esquinas o elimine antes ese triángulo.</numerusform>
            <numerusform>%n triángulos se reducirían a una línea o a un punto (el primero sería el triángulo %1). Separe sus esquinas o elimine antes esos triángulos.</numerusform>
        </translation>
    </message>
    <message>
        <source>A triangle would use a vertex that does not exist.</source>
        <translation>Un triángulo usaría un vértice que no existe.</translation>
    </message>
    <message>
        <source>The model would have %1 vertices; MS3D files hold at most %2. Delete or weld vertices first.</source>
        <translation>El modelo tendría %1 vértices; los archivos MS3D admiten como mucho %2. Elimine o suelde vértices antes.</translation>
    </message>
    <message>
        <source>The model would have %1 triangles; MS3D files hold at most %2. Delete triangles first.</source>
        <translation>El modelo tendría %1 triángulos; los archivos MS3D admiten como mucho %2. Elimine triángulos antes.</translation>
    </message>
    <message>
        <source>The model would have %1 groups; MS3D files hold at most %2. Delete or merge groups first.</source>
        <translation>El modelo tendría %1 grupos; los archivos MS3D admiten como mucho %2. Elimine o fusione grupos antes.</translation>
    </message>
    <message>
        <source>The model would have %1 materials; MS3D files hold at most %2. Delete materials first.</source>
        <translation>El modelo tendría %1 materiales; los archivos MS3D admiten como mucho %2. Elimine materiales antes.</translation>
    </message>
    <message>
        <source>A vertex would be moved beyond the range of coordinates a model can hold.</source>
        <translation>Un vértice quedaría fuera del rango de coordenadas que puede contener un modelo.</translation>
    </message>
    <message>
        <source>Group &apos;%1&apos; would have %2 triangles; MS3D groups hold at most %3. Split the group first.</source>
        <translation>El grupo &apos;%1&apos; tendría %2 triángulos; los grupos MS3D admiten como mucho %3. Divida antes el grupo.</translation>
    </message>
    <message>
        <source>A normal or texture coordinate would not be a finite number.</source>
        <translation>Una normal o una coordenada de textura no sería un número finito.</translation>
    </message>
    <message>
        <source>A group name cannot be empty.</source>
        <translation>El nombre de un grupo no puede estar vacío.</translation>
    </message>
    <message>
        <source>A material name cannot be empty.</source>
        <translation>El nombre de un material no puede estar vacío.</translation>
    </message>
    <message>
        <source>The group name &apos;%1&apos; contains &apos;%2&apos;, which MS3D files cannot store (they hold Latin-1 letters, digits and signs only). Use &apos;%3&apos; instead.</source>
        <translation>El nombre de grupo &apos;%1&apos; contiene &apos;%2&apos;, que los archivos MS3D no pueden guardar (solo admiten letras, dígitos y signos Latin-1). Use &apos;%3&apos; en su lugar.</translation>
    </message>
    <message>
        <source>The material name &apos;%1&apos; contains &apos;%2&apos;, which MS3D files cannot store (they hold Latin-1 letters, digits and signs only). Use &apos;%3&apos; instead.</source>
        <translation>El nombre de material &apos;%1&apos; contiene &apos;%2&apos;, que los archivos MS3D no pueden guardar (solo admiten letras, dígitos y signos Latin-1). Use &apos;%3&apos; en su lugar.</translation>
    </message>
    <message>
        <source>The group name &apos;%1&apos; has %2 characters; MS3D files hold at most %3. Shorten it, for example to &apos;%4&apos;.</source>
        <translation>El nombre de grupo &apos;%1&apos; tiene %2 caracteres; los archivos MS3D admiten como mucho %3. Acórtelo, por ejemplo a &apos;%4&apos;.</translation>
    </message>
    <message>
        <source>The material name &apos;%1&apos; has %2 characters; MS3D files hold at most %3. Shorten it, for example to &apos;%4&apos;.</source>
        <translation>El nombre de material &apos;%1&apos; tiene %2 caracteres; los archivos MS3D admiten como mucho %3. Acórtelo, por ejemplo a &apos;%4&apos;.</translation>
    </message>
    <message>
        <source>%1 must be between %2 and %3 (it is %4).</source>
        <translation>%1 debe estar entre %2 y %3 (es %4).</translation>
    </message>
    <message>
        <source>The model would have %1 vertices and %2 triangles; MS3D files hold at most %3 of each. %4</source>
        <translation>El modelo tendría %1 vértices y %2 triángulos; los archivos MS3D admiten como mucho %3 de cada. %4</translation>
    </message>
    <message>
        <source>The group for the new primitive does not exist.</source>
        <translation>El grupo de la nueva primitiva no existe.</translation>
    </message>
    <message>
        <source>The number of slices</source>
        <translation>El número de segmentos</translation>
    </message>
    <message>
        <source>The number of stacks</source>
        <translation>El número de anillos</translation>
    </message>
    <message>
        <source>The number of subdivisions</source>
        <translation>El número de subdivisiones</translation>
    </message>
    <message>
        <source>The number of sides</source>
        <translation>El número de lados</translation>
    </message>
    <message>
        <source>The number of divisions</source>
        <translation>El número de divisiones</translation>
    </message>
    <message>
        <source>The position or size of the primitive is not a finite number.</source>
        <translation>La posición o el tamaño de la primitiva no es un número finito.</translation>
    </message>
    <message>
        <source>The size of the primitive must be greater than zero along each axis.</source>
        <translation>El tamaño de la primitiva debe ser mayor que cero en cada eje.</translation>
    </message>
    <message>
        <source>Use fewer slices or stacks.</source>
        <translation>Use menos segmentos o anillos.</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <source>Add sphere</source>
        <translation>Añadir esfera</translation>
    </message>
    <message>
        <source>Use fewer subdivisions.</source>
        <translation>Use menos subdivisiones.</translation>
    </message>
    <message>
        <source>GeoSphere</source>
        <translation>Geoesfera</translation>
    </message>
    <message>
        <source>Add geosphere</source>
        <translation>Añadir geoesfera</translation>
    </message>
    <message>
        <source>Delete triangles first.</source>
        <translation>Elimine triángulos antes.</translation>
    </message>
    <message>
        <source>Box</source>
        <translation>Caja</translation>
    </message>
    <message>
        <source>Add box</source>
        <translation>Añadir caja</translation>
    </message>
    <message>
        <source>Use fewer sides or stacks.</source>
        <translation>Use menos lados o anillos.</translation>
    </message>
    <message>
        <source>Cylinder</source>
        <translation>Cilindro</translation>
    </message>
    <message>
        <source>Add cylinder</source>
        <translation>Añadir cilindro</translation>
    </message>
    <message>
        <source>Use fewer divisions.</source>
        <translation>Use menos divisiones.</translation>
    </message>
    <message>
        <source>Plane</source>
        <translation>Plano</translation>
    </message>
    <message>
        <source>Add plane</source>
        <translation>Añadir plano</translation>
    </message>
    <message>
        <source>The texture &apos;%1&apos; is a folder, not an image file.</source>
        <translation>La textura &apos;%1&apos; es una carpeta, no un archivo de imagen.</translation>
    </message>
    <message>
        <source>The texture &apos;%1&apos; was not found (looked for it beside the project and in its textures folder, also with other image extensions).</source>
        <translation>No se ha encontrado la textura &apos;%1&apos; (se ha buscado junto al proyecto y en su carpeta de texturas, también con otras extensiones de imagen).</translation>
    </message>
    <message>
        <source>The texture &apos;%1&apos; (%2) cannot be read as an image: %3.</source>
        <translation>La textura &apos;%1&apos; (%2) no se puede leer como imagen: %3.</translation>
    </message>
    <message>
        <source>Select the two triangles that share the edge to turn.</source>
        <translation>Seleccione los dos triángulos que comparten la arista que girar.</translation>
    </message>
    <message>
        <source>These triangles share their edge with other triangles too (a non-manifold edge); Turn Edge needs an edge between exactly two triangles.</source>
        <translation>Estos triángulos comparten su arista también con otros triángulos (una arista no variedad); Girar arista necesita una arista entre exactamente dos triángulos.</translation>
    </message>
    <message>
        <source>The two triangles do not share an edge.</source>
        <translation>Los dos triángulos no comparten ninguna arista.</translation>
    </message>
    <message>
        <source>The other diagonal of these two triangles is already an edge; turning this one would duplicate it.</source>
        <translation>La otra diagonal de estos dos triángulos ya es una arista; girar esta la duplicaría.</translation>
    </message>
    <message>
        <source>Turn edge</source>
        <translation>Girar arista</translation>
    </message>
    <message>
        <source>Select the faces to subdivide first.</source>
        <translation>Seleccione antes las caras que subdividir.</translation>
    </message>
    <message numerus="yes">
        <source>Subdivide %n face(s)</source>
        <translation>
            <numerusform>Subdividir %n cara</numerusform>
            <numerusform>Subdividir %n caras</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the faces to map first.</source>
        <translation>Seleccione antes las caras que mapear.</translation>
    </message>
    <message>
        <source>The selected faces are edge-on in this view; project them from a view that shows them.</source>
        <translation>En esta vista las caras seleccionadas se ven de canto; proyéctelas desde una vista que las muestre.</translation>
    </message>
    <message numerus="yes">
        <source>Project %n face(s) from the view</source>
        <translation>
            <numerusform>Proyectar %n cara desde la vista</numerusform>
            <numerusform>Proyectar %n caras desde la vista</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the texture coordinates to change first.</source>
        <translation>Seleccione antes las coordenadas de textura que cambiar.</translation>
    </message>
    <message>
        <source>The transform is not a finite number.</source>
        <translation>La transformación no es un número finito.</translation>
    </message>
    <message>
        <source>A texture coordinate would not be a finite number.</source>
        <translation>Una coordenada de textura no sería un número finito.</translation>
    </message>
    <message>
        <source>Move texture coordinates</source>
        <translation>Mover coordenadas de textura</translation>
    </message>
    <message>
        <source>Scale texture coordinates</source>
        <translation>Escalar coordenadas de textura</translation>
    </message>
    <message>
        <source>Rotate texture coordinates</source>
        <translation>Rotar coordenadas de textura</translation>
    </message>
    <message>
        <source>Select the vertices to transform first.</source>
        <translation>Seleccione antes los vértices que transformar.</translation>
    </message>
    <message>
        <source>The grid step must be a positive number.</source>
        <translation>El paso de la cuadrícula debe ser un número positivo.</translation>
    </message>
    <message numerus="yes">
        <source>Move %n vertex(es)</source>
        <translation>
            <numerusform>Mover %n vértice</numerusform>
            <numerusform>Mover %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Rotate %n vertex(es)</source>
        <translation>
            <numerusform>Rotar %n vértice</numerusform>
            <numerusform>Rotar %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Scale %n vertex(es)</source>
        <translation>
            <numerusform>Escalar %n vértice</numerusform>
            <numerusform>Escalar %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Mirror %n vertex(es)</source>
        <translation>
            <numerusform>Reflejar %n vértice</numerusform>
            <numerusform>Reflejar %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Flatten %n vertex(es)</source>
        <translation>
            <numerusform>Aplanar %n vértice</numerusform>
            <numerusform>Aplanar %n vértices</numerusform>
        </translation>
    </message>
    <message>
        <source>The depth of the plane is not a finite number.</source>
        <translation>La profundidad del plano no es un número finito.</translation>
    </message>
    <message numerus="yes">
        <source>Align %n vertex(es) to the sketch plane</source>
        <translation>
            <numerusform>Alinear %n vértice con el plano del boceto</numerusform>
            <numerusform>Alinear %n vértices con el plano del boceto</numerusform>
        </translation>
    </message>
    <message>
        <source>Select at least two vertices to snap together.</source>
        <translation>Seleccione al menos dos vértices que juntar.</translation>
    </message>
    <message numerus="yes">
        <source>Snap %n vertices together</source>
        <translation>
            <numerusform>Juntar %n vértice</numerusform>
            <numerusform>Juntar %n vértices</numerusform>
        </translation>
    </message>
    <message>
        <source>Select at least two vertices to weld together.</source>
        <translation>Seleccione al menos dos vértices que soldar.</translation>
    </message>
    <message numerus="yes">
        <source>Welding these vertices would collapse %n triangle(s) that use two of them. Delete those triangles first, or weld again removing them.</source>
        <translation>
            <numerusform>Soldar estos vértices reduciría %n triángulo que usa dos de ellos. Elimine antes ese triángulo o vuelva a soldar eliminándolo.</numerusform>
            <numerusform>Soldar estos vértices reduciría %n triángulos que usan dos de ellos. Elimine antes esos triángulos o vuelva a soldar eliminándolos.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Weld %n vertices together</source>
        <translation>
            <numerusform>Soldar %n vértice</numerusform>
            <numerusform>Soldar %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n collapsed triangle(s) removed.</source>
        <translation>
            <numerusform>Se ha eliminado %n triángulo degenerado.</numerusform>
            <numerusform>Se han eliminado %n triángulos degenerados.</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the vertices to unweld first.</source>
        <translation>Seleccione antes los vértices que separar.</translation>
    </message>
    <message>
        <source>Unweld vertices</source>
        <translation>Separar vértices</translation>
    </message>
    <message numerus="yes">
        <source>Unweld %n vertex(es)</source>
        <translation>
            <numerusform>Separar %n vértice</numerusform>
            <numerusform>Separar %n vértices</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Ms3dFit</name>
    <message>
        <source>%1 vertices: MS3D holds at most %2</source>
        <translation>%1 vértices: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 triangles: MS3D holds at most %2</source>
        <translation>%1 triángulos: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 groups: MS3D holds at most %2</source>
        <translation>%1 grupos: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 materials: MS3D holds at most %2</source>
        <translation>%1 materiales: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 joints: MS3D holds at most %2</source>
        <translation>%1 articulaciones: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>group “%1” has %2 triangles: MS3D holds at most %3 per group</source>
        <translation>el grupo «%1» tiene %2 triángulos: MS3D admite como mucho %3 por grupo</translation>
    </message>
    <message>
        <source>group name “%1”: MS3D stores at most 31 Latin-1 characters</source>
        <translation>nombre de grupo «%1»: MS3D guarda como mucho 31 caracteres Latin-1</translation>
    </message>
    <message>
        <source>material name “%1”: MS3D stores at most 31 Latin-1 characters</source>
        <translation>nombre de material «%1»: MS3D guarda como mucho 31 caracteres Latin-1</translation>
    </message>
    <message>
        <source>texture path “%1”: MS3D stores at most 127 Latin-1 characters</source>
        <translation>ruta de textura «%1»: MS3D guarda como mucho 127 caracteres Latin-1</translation>
    </message>
    <message>
        <source>joint name “%1”: MS3D needs a unique name of at most 31 Latin-1 characters</source>
        <translation>nombre de articulación «%1»: MS3D necesita un nombre único de 31 caracteres Latin-1 como mucho</translation>
    </message>
    <message>
        <source>joint “%1” has more than %2 keys in a channel</source>
        <translation>la articulación «%1» tiene más de %2 claves en un canal</translation>
    </message>
    <message>
        <source>vertex %1 has weights that are not whole percents (MS3D stores whole percents)</source>
        <translation>el vértice %1 tiene pesos que no son porcentajes enteros (MS3D guarda porcentajes enteros)</translation>
    </message>
    <message>
        <source>texture path “%1” shortened to “%2”</source>
        <translation>ruta de textura «%1» acortada a «%2»</translation>
    </message>
    <message numerus="yes">
        <source>%n vertices: weights rounded to whole percents</source>
        <translation>
            <numerusform>%n vértice: pesos redondeados a porcentajes enteros</numerusform>
            <numerusform>%n vértices: pesos redondeados a porcentajes enteros</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Ms3dFormat</name>
    <message>
        <source>MilkShape 3D</source>
        <translation>MilkShape 3D</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message numerus="yes">
        <source>%n triangle(s) share edges or corners in a way a manifold mesh cannot; they were kept with their own copies of the corners</source>
        <translation>
            <numerusform>%n triángulo comparte aristas o esquinas de un modo que una malla variedad no admite; se conservó con sus propias copias de las esquinas</numerusform>
            <numerusform>%n triángulos comparten aristas o esquinas de un modo que una malla variedad no admite; se conservaron con sus propias copias de las esquinas</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 bytes at the end of the file were not understood and will not be saved again</source>
        <translation>%1 bytes al final del archivo no se entendieron y no se volverán a guardar</translation>
    </message>
    <message>
        <source>reference image &apos;%1&apos; (%2 view) cannot be decoded as an image; it is kept but not shown</source>
        <translation>la imagen de referencia &apos;%1&apos; (vista %2) no se puede descodificar como imagen; se conserva pero no se muestra</translation>
    </message>
    <message>
        <source>%1 vertices: MS3D holds at most %2</source>
        <translation>%1 vértices: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 triangles: MS3D holds at most %2</source>
        <translation>%1 triángulos: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 joints: MS3D holds at most %2</source>
        <translation>%1 articulaciones: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 materials: MS3D holds at most %2</source>
        <translation>%1 materiales: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 groups: MS3D holds at most %2</source>
        <translation>%1 grupos: MS3D admite como mucho %2</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; has characters MS3D cannot store (Latin-1 only)</source>
        <translation>%1 &apos;%2&apos; tiene caracteres que MS3D no puede guardar (solo Latin-1)</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; is longer than %3 characters, the MS3D limit</source>
        <translation>%1 &apos;%2&apos; tiene más de %3 caracteres, el límite de MS3D</translation>
    </message>
    <message>
        <source>vertex %1 is weighted to a joint that does not exist</source>
        <translation>el vértice %1 tiene peso en una articulación que no existe</translation>
    </message>
    <message>
        <source>vertex %1 has weights that are not whole percents; MS3D stores whole percents (quantise the weights first)</source>
        <translation>el vértice %1 tiene pesos que no son porcentajes enteros; MS3D guarda porcentajes enteros (cuantice los pesos antes)</translation>
    </message>
    <message>
        <source>Group name</source>
        <translation>Nombre del grupo</translation>
    </message>
    <message>
        <source>group %1 has %2 triangles: MS3D holds at most %3 per group</source>
        <translation>el grupo %1 tiene %2 triángulos: MS3D admite como mucho %3 por grupo</translation>
    </message>
    <message>
        <source>Material name</source>
        <translation>Nombre del material</translation>
    </message>
    <message>
        <source>Texture path</source>
        <translation>Ruta de la textura</translation>
    </message>
    <message>
        <source>Alpha map path</source>
        <translation>Ruta del mapa alfa</translation>
    </message>
    <message>
        <source>Joint name</source>
        <translation>Nombre de la articulación</translation>
    </message>
    <message>
        <source>joint %1 has no name; MS3D refers to joints by name</source>
        <translation>la articulación %1 no tiene nombre; MS3D se refiere a las articulaciones por su nombre</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has more than %2 keys in a channel</source>
        <translation>la articulación &apos;%1&apos; tiene más de %2 claves en un canal</translation>
    </message>
    <message>
        <source>joints were reordered so that each parent comes before its children; saving writes them in that order</source>
        <translation>se han reordenado las articulaciones para que cada padre vaya antes que sus hijas; al guardar se escriben en ese orden</translation>
    </message>
    <message>
        <source>names cut to the 31 characters MS3D can store: %1</source>
        <translation>nombres recortados a los 31 caracteres que MS3D puede guardar: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n group triangle list(s) do not match the triangles&apos; groups; they will be rebuilt from the triangles when saved</source>
        <translation>
            <numerusform>%n lista de triángulos de grupo no coincide con los grupos de los triángulos; se reconstruirá a partir de los triángulos al guardar</numerusform>
            <numerusform>%n listas de triángulos de grupo no coinciden con los grupos de los triángulos; se reconstruirán a partir de los triángulos al guardar</numerusform>
        </translation>
    </message>
    <message>
        <source>joint names were changed so that each is unique and MS3D can store it (children attach to the first joint of a repeated name): %1</source>
        <translation>se han cambiado nombres de articulaciones para que cada uno sea único y MS3D pueda guardarlo (las hijas se unen a la primera articulación de un nombre repetido): %1</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; is saved as a root: the parent &apos;%2&apos; its file named was not found, and a joint of that name exists now</source>
        <translation>la articulación &apos;%1&apos; se guarda como raíz: no se encontró el padre &apos;%2&apos; que nombraba su archivo, y ahora existe una articulación con ese nombre</translation>
    </message>
</context>
<context>
    <name>Ms3dNames</name>
    <message>
        <source>“%1” → “%2”</source>
        <translation>«%1» → «%2»</translation>
    </message>
</context>
<context>
    <name>Ms3dReader</name>
    <message>
        <source>joint %1 has the same name &apos;%2&apos; as joint %3; children attach to joint %3</source>
        <translation>la articulación %1 tiene el mismo nombre &apos;%2&apos; que la articulación %3; las hijas se unen a la articulación %3</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: parent &apos;%2&apos; matched joint &apos;%3&apos; ignoring case</source>
        <translation>articulación &apos;%1&apos;: el padre &apos;%2&apos; coincidió con la articulación &apos;%3&apos; sin distinguir mayúsculas</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: parent &apos;%2&apos; not found; treated as a root</source>
        <translation>articulación &apos;%1&apos;: no se encontró el padre &apos;%2&apos;; se trata como raíz</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; is its own ancestor (cycle %2)</source>
        <translation>la articulación &apos;%1&apos; es su propio antepasado (ciclo %2)</translation>
    </message>
    <message>
        <source>truncated: %1 needs %2 bytes but only %3 remain</source>
        <translation>truncado: %1 necesita %2 bytes pero solo quedan %3</translation>
    </message>
    <message>
        <source>%1 %2: MS3D holds at most %3</source>
        <translation>%1 %2: MS3D admite como mucho %3</translation>
    </message>
    <message>
        <source>truncated: %1 %2 need at least %3 bytes but only %4 remain</source>
        <translation>truncado: %1 %2 necesitan al menos %3 bytes pero solo quedan %4</translation>
    </message>
    <message>
        <source>truncated: the header needs %1 bytes but the file has %2</source>
        <translation>truncado: la cabecera necesita %1 bytes pero el archivo tiene %2</translation>
    </message>
    <message>
        <source>not a MilkShape 3D file (the magic is not MS3D000000)</source>
        <translation>no es un archivo de MilkShape 3D (la firma no es MS3D000000)</translation>
    </message>
    <message>
        <source>unsupported version %1 (3 or 4 expected)</source>
        <translation>versión no admitida %1 (se espera 3 o 4)</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>vértices</translation>
    </message>
    <message>
        <source>vertex %1: the position is not a finite number</source>
        <translation>vértice %1: la posición no es un número finito</translation>
    </message>
    <message>
        <source>triangles</source>
        <translation>triángulos</translation>
    </message>
    <message>
        <source>triangle %1: vertex index %2 is out of range (%3 vertices)</source>
        <translation>triángulo %1: el índice de vértice %2 está fuera de rango (%3 vértices)</translation>
    </message>
    <message>
        <source>triangle %1: a normal is not a finite number</source>
        <translation>triángulo %1: una normal no es un número finito</translation>
    </message>
    <message>
        <source>triangle %1: a texture coordinate is not a finite number</source>
        <translation>triángulo %1: una coordenada de textura no es un número finito</translation>
    </message>
    <message>
        <source>groups</source>
        <translation>grupos</translation>
    </message>
    <message>
        <source>group %1</source>
        <translation>grupo %1</translation>
    </message>
    <message>
        <source>the %1 triangle indices of group %2</source>
        <translation>los %1 índices de triángulo del grupo %2</translation>
    </message>
    <message>
        <source>group %1: triangle index %2 is out of range (%3 triangles)</source>
        <translation>grupo %1: el índice de triángulo %2 está fuera de rango (%3 triángulos)</translation>
    </message>
    <message>
        <source>triangle %1: group index %2 is out of range (%3 groups)</source>
        <translation>triángulo %1: el índice de grupo %2 está fuera de rango (%3 grupos)</translation>
    </message>
    <message>
        <source>materials</source>
        <translation>materiales</translation>
    </message>
    <message>
        <source>material %1: a colour, shininess or transparency is not a finite number</source>
        <translation>material %1: un color, el brillo o la transparencia no es un número finito</translation>
    </message>
    <message>
        <source>group %1: material index %2 is out of range (%3 materials)</source>
        <translation>grupo %1: el índice de material %2 está fuera de rango (%3 materiales)</translation>
    </message>
    <message>
        <source>the keyframer section</source>
        <translation>la sección de fotogramas clave</translation>
    </message>
    <message>
        <source>the frame rate or current time is not a finite number</source>
        <translation>la frecuencia de fotogramas o el tiempo actual no es un número finito</translation>
    </message>
    <message>
        <source>joint %1 (&apos;%2&apos;): rotation key %3 is not a finite number</source>
        <translation>articulación %1 (&apos;%2&apos;): la clave de rotación %3 no es un número finito</translation>
    </message>
    <message>
        <source>joint %1 (&apos;%2&apos;): translation key %3 is not a finite number</source>
        <translation>articulación %1 (&apos;%2&apos;): la clave de traslación %3 no es un número finito</translation>
    </message>
    <message>
        <source>joints</source>
        <translation>articulaciones</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>articulación %1</translation>
    </message>
    <message>
        <source>joint %1 (&apos;%2&apos;): the rest rotation or position is not a finite number</source>
        <translation>articulación %1 (&apos;%2&apos;): la rotación o la posición de reposo no es un número finito</translation>
    </message>
    <message>
        <source>the %1 rotation and %2 translation keys of joint %3</source>
        <translation>las %1 claves de rotación y %2 de traslación de la articulación %3</translation>
    </message>
    <message>
        <source>vertex %1: joint index %2 is out of range (%3 joints)</source>
        <translation>vértice %1: el índice de articulación %2 está fuera de rango (%3 articulaciones)</translation>
    </message>
    <message>
        <source>%1 at byte %2: unknown sub-version %3; the last %4 bytes are kept but not interpreted</source>
        <translation>%1 en el byte %2: subversión desconocida %3; los últimos %4 bytes se conservan pero no se interpretan</translation>
    </message>
    <message>
        <source>comment %1</source>
        <translation>comentario %1</translation>
    </message>
    <message>
        <source>a comment length</source>
        <translation>una longitud de comentario</translation>
    </message>
    <message>
        <source>%1: negative length %2</source>
        <translation>%1: longitud negativa %2</translation>
    </message>
    <message>
        <source>truncated: %1: a text of %2 bytes runs past the end of the file (%3 bytes left)</source>
        <translation>truncado: %1: un texto de %2 bytes pasa del final del archivo (quedan %3 bytes)</translation>
    </message>
    <message>
        <source>the comments sub-version</source>
        <translation>la subversión de los comentarios</translation>
    </message>
    <message>
        <source>the model comment flag</source>
        <translation>el indicador de comentario del modelo</translation>
    </message>
    <message>
        <source>model comment flag %1 (0 or 1 expected)</source>
        <translation>indicador de comentario del modelo %1 (se espera 0 o 1)</translation>
    </message>
    <message>
        <source>model comment</source>
        <translation>comentario del modelo</translation>
    </message>
    <message>
        <source>the vertex extra sub-version</source>
        <translation>la subversión del extra de vértices</translation>
    </message>
    <message>
        <source>%1 vertex extra records</source>
        <translation>%1 registros extra de vértice</translation>
    </message>
    <message>
        <source>the joint extra sub-version</source>
        <translation>la subversión del extra de articulaciones</translation>
    </message>
    <message>
        <source>%1 joint colours</source>
        <translation>%1 colores de articulación</translation>
    </message>
    <message>
        <source>joint %1: the colour is not a finite number</source>
        <translation>articulación %1: el color no es un número finito</translation>
    </message>
    <message>
        <source>the model extra sub-version</source>
        <translation>la subversión del extra del modelo</translation>
    </message>
    <message>
        <source>the model extra values</source>
        <translation>los valores extra del modelo</translation>
    </message>
    <message>
        <source>the joint size is not a finite number</source>
        <translation>el tamaño de articulación no es un número finito</translation>
    </message>
    <message>
        <source>the alpha reference is not a finite number</source>
        <translation>la referencia alfa no es un número finito</translation>
    </message>
    <message>
        <source>%1 bytes after the model extra block at byte %2 are kept but not interpreted</source>
        <translation>%1 bytes tras el bloque extra del modelo en el byte %2 se conservan pero no se interpretan</translation>
    </message>
    <message>
        <source>the count of %1</source>
        <translation>el número de %1</translation>
    </message>
    <message>
        <source>negative count %2 of %1</source>
        <translation>número negativo %2 de %1</translation>
    </message>
    <message>
        <source>%1, entry %2: index %3 is out of range (%4 items)</source>
        <translation>%1, entrada %2: el índice %3 está fuera de rango (%4 elementos)</translation>
    </message>
    <message>
        <source>group comments</source>
        <translation>comentarios de grupo</translation>
    </message>
    <message>
        <source>material comments</source>
        <translation>comentarios de material</translation>
    </message>
    <message>
        <source>joint comments</source>
        <translation>comentarios de articulación</translation>
    </message>
</context>
<context>
    <name>Ms3dWriter</name>
    <message>
        <source>%1 &apos;%2&apos; is %3 bytes long: MS3D holds at most %4</source>
        <translation>%1 &apos;%2&apos; tiene %3 bytes: MS3D admite como mucho %4</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; contains a NUL byte</source>
        <translation>%1 &apos;%2&apos; contiene un byte NUL</translation>
    </message>
    <message>
        <source>%1 %2: MS3D holds at most %3</source>
        <translation>%1 %2: MS3D admite como mucho %3</translation>
    </message>
    <message>
        <source>%1: index %2 is out of range (%3 %4)</source>
        <translation>%1: el índice %2 está fuera de rango (%3 %4)</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>vértices</translation>
    </message>
    <message>
        <source>triangles</source>
        <translation>triángulos</translation>
    </message>
    <message>
        <source>groups</source>
        <translation>grupos</translation>
    </message>
    <message>
        <source>materials</source>
        <translation>materiales</translation>
    </message>
    <message>
        <source>joints</source>
        <translation>articulaciones</translation>
    </message>
    <message>
        <source>vertex %1: the position is not a finite number</source>
        <translation>vértice %1: la posición no es un número finito</translation>
    </message>
    <message>
        <source>vertex %1 joint</source>
        <translation>articulación del vértice %1</translation>
    </message>
    <message>
        <source>triangle %1 vertex</source>
        <translation>vértice del triángulo %1</translation>
    </message>
    <message>
        <source>triangle %1 group</source>
        <translation>grupo del triángulo %1</translation>
    </message>
    <message>
        <source>triangle %1: a normal or texture coordinate is not a finite number</source>
        <translation>triángulo %1: una normal o coordenada de textura no es un número finito</translation>
    </message>
    <message>
        <source>group name</source>
        <translation>nombre de grupo</translation>
    </message>
    <message>
        <source>triangles in group &apos;%1&apos;</source>
        <translation>triángulos del grupo &apos;%1&apos;</translation>
    </message>
    <message>
        <source>group %1 material</source>
        <translation>material del grupo %1</translation>
    </message>
    <message>
        <source>group %1 triangle</source>
        <translation>triángulo del grupo %1</translation>
    </message>
    <message>
        <source>material name</source>
        <translation>nombre de material</translation>
    </message>
    <message>
        <source>texture path</source>
        <translation>ruta de la textura</translation>
    </message>
    <message>
        <source>alpha map path</source>
        <translation>ruta del mapa alfa</translation>
    </message>
    <message>
        <source>material %1: a value is not a finite number</source>
        <translation>material %1: un valor no es un número finito</translation>
    </message>
    <message>
        <source>the frame rate or current time is not a finite number</source>
        <translation>la frecuencia de fotogramas o el tiempo actual no es un número finito</translation>
    </message>
    <message>
        <source>joint name</source>
        <translation>nombre de articulación</translation>
    </message>
    <message>
        <source>parent name</source>
        <translation>nombre del padre</translation>
    </message>
    <message>
        <source>rotation keys on joint &apos;%1&apos;</source>
        <translation>claves de rotación de la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>translation keys on joint &apos;%1&apos;</source>
        <translation>claves de traslación de la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: a rest value or key is not a finite number</source>
        <translation>articulación &apos;%1&apos;: un valor de reposo o una clave no es un número finito</translation>
    </message>
    <message>
        <source>comments</source>
        <translation>comentarios</translation>
    </message>
    <message>
        <source>vertex extra</source>
        <translation>extra de vértice</translation>
    </message>
    <message>
        <source>joint extra</source>
        <translation>extra de articulación</translation>
    </message>
    <message>
        <source>model extra</source>
        <translation>extra del modelo</translation>
    </message>
    <message>
        <source>the %1 block is present but the %2 block before it is not (the blocks have no IDs, only an order)</source>
        <translation>el bloque %1 está presente pero no el bloque %2 que lo precede (los bloques no tienen identificadores, solo un orden)</translation>
    </message>
    <message>
        <source>group comment</source>
        <translation>comentario de grupo</translation>
    </message>
    <message>
        <source>material comment</source>
        <translation>comentario de material</translation>
    </message>
    <message>
        <source>joint comment</source>
        <translation>comentario de articulación</translation>
    </message>
    <message>
        <source>the vertex extra block has %1 records for %2 vertices</source>
        <translation>el bloque extra de vértices tiene %1 registros para %2 vértices</translation>
    </message>
    <message>
        <source>vertex extra sub-version %1 is unknown</source>
        <translation>la subversión %1 del extra de vértices es desconocida</translation>
    </message>
    <message>
        <source>vertex %1 extra joint</source>
        <translation>articulación extra del vértice %1</translation>
    </message>
    <message>
        <source>the joint extra block has %1 colours for %2 joints</source>
        <translation>el bloque extra de articulaciones tiene %1 colores para %2 articulaciones</translation>
    </message>
    <message>
        <source>a joint colour is not a finite number</source>
        <translation>un color de articulación no es un número finito</translation>
    </message>
    <message>
        <source>the joint size or alpha reference is not a finite number</source>
        <translation>el tamaño de articulación o la referencia alfa no es un número finito</translation>
    </message>
    <message numerus="yes">
        <source>compatible export: %n comment(s) left out (Assimp refuses files with comments)</source>
        <translation>
            <numerusform>exportación compatible: se omitió %n comentario (Assimp rechaza archivos con comentarios)</numerusform>
            <numerusform>exportación compatible: se omitieron %n comentarios (Assimp rechaza archivos con comentarios)</numerusform>
        </translation>
    </message>
    <message>
        <source>compatible export: Assimp refuses files with no group</source>
        <translation>exportación compatible: Assimp rechaza archivos sin ningún grupo</translation>
    </message>
    <message>
        <source>compatible export: Assimp refuses files with more than 32767 triangles (%1)</source>
        <translation>exportación compatible: Assimp rechaza archivos con más de 32767 triángulos (%1)</translation>
    </message>
    <message>
        <source>compatible export: Assimp drops joint &apos;%1&apos; and its children (parent &apos;%2&apos; does not exist)</source>
        <translation>exportación compatible: Assimp descarta la articulación &apos;%1&apos; y sus hijas (el padre &apos;%2&apos; no existe)</translation>
    </message>
    <message>
        <source>%1 bytes of uninterpreted data (from byte %2 of the file read) were not written</source>
        <translation>no se escribieron %1 bytes de datos sin interpretar (desde el byte %2 del archivo leído)</translation>
    </message>
    <message>
        <source>cannot write the file: %1</source>
        <translation>no se puede escribir el archivo: %1</translation>
    </message>
    <message>
        <source>cannot save the file: %1</source>
        <translation>no se puede guardar el archivo: %1</translation>
    </message>
    <message>
        <source>bytes in %1</source>
        <translation>bytes en %1</translation>
    </message>
    <message>
        <source>bytes in the model comment</source>
        <translation>bytes en el comentario del modelo</translation>
    </message>
</context>
<context>
    <name>OpenMeshFormat</name>
    <message>
        <source>Wavefront OBJ</source>
        <translation>Wavefront OBJ</translation>
    </message>
    <message>
        <source>Object File Format (OFF)</source>
        <translation>Object File Format (OFF)</translation>
    </message>
    <message>
        <source>Stanford PLY</source>
        <translation>Stanford PLY</translation>
    </message>
    <message>
        <source>STL (stereolithography)</source>
        <translation>STL (estereolitografía)</translation>
    </message>
    <message>
        <source>OpenMesh</source>
        <translation>OpenMesh</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n times)</source>
        <translation>
            <numerusform>%1 (%n vez)</numerusform>
            <numerusform>%1 (%n veces)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices have different texture coordinates on different faces; this format keeps one per vertex (the first)</source>
        <translation>
            <numerusform>%n vértice tiene coordenadas de textura distintas en caras distintas; este formato guarda una por vértice (la primera)</numerusform>
            <numerusform>%n vértices tienen coordenadas de textura distintas en caras distintas; este formato guarda una por vértice (la primera)</numerusform>
        </translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <source>vertex %1 is out of range (the file has %2 vertices)</source>
        <translation>el vértice %1 está fuera de rango (el archivo tiene %2 vértices)</translation>
    </message>
    <message>
        <source>halfedge %1 is out of range (the file has %2 halfedges)</source>
        <translation>la semiarista %1 está fuera de rango (el archivo tiene %2 semiaristas)</translation>
    </message>
    <message>
        <source>the file holds more vertices than it declares</source>
        <translation>el archivo contiene más vértices de los que declara</translation>
    </message>
    <message>
        <source>the file holds more edges than it declares</source>
        <translation>el archivo contiene más aristas de las que declara</translation>
    </message>
    <message>
        <source>the file holds more faces than it declares</source>
        <translation>el archivo contiene más caras de las que declara</translation>
    </message>
    <message>
        <source>inconsistent topology at halfedge %1</source>
        <translation>topología incoherente en la semiarista %1</translation>
    </message>
    <message>
        <source>inconsistent topology at face %1</source>
        <translation>topología incoherente en la cara %1</translation>
    </message>
    <message>
        <source>cannot make a temporary copy: %1</source>
        <translation>no se puede hacer una copia temporal: %1</translation>
    </message>
    <message>
        <source>no destination for the content</source>
        <translation>no hay destino para el contenido</translation>
    </message>
    <message>
        <source>cannot open the file: %1</source>
        <translation>no se puede abrir el archivo: %1</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>el archivo está vacío</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>no se puede leer el archivo: %1</translation>
    </message>
    <message>
        <source>%1 (the content looks like a %2 file; is the extension right?)</source>
        <translation>%1 (el contenido parece de un archivo %2; ¿es correcta la extensión?)</translation>
    </message>
    <message>
        <source>OpenMesh read %1 of the %2 vertices and %3 of the %4 faces the header declares</source>
        <translation>OpenMesh leyó %1 de los %2 vértices y %3 de las %4 caras que declara la cabecera</translation>
    </message>
    <message>
        <source>not enough memory to read the file</source>
        <translation>no hay memoria suficiente para leer el archivo</translation>
    </message>
    <message>
        <source>OpenMesh failed: %1</source>
        <translation>OpenMesh falló: %1</translation>
    </message>
    <message>
        <source>no details</source>
        <translation>sin detalles</translation>
    </message>
    <message>
        <source>OpenMesh could not read the file as %1 (%2)</source>
        <translation>OpenMesh no pudo leer el archivo como %1 (%2)</translation>
    </message>
    <message>
        <source>%1 polygons with more than three corners were split into %2 triangles</source>
        <translation>%1 polígonos de más de tres esquinas se dividieron en %2 triángulos</translation>
    </message>
    <message>
        <source>OpenMesh: %1</source>
        <translation>OpenMesh: %1</translation>
    </message>
    <message>
        <source>vertex %1 has a coordinate that is not a finite number (%2, %3, %4)</source>
        <translation>el vértice %1 tiene una coordenada que no es un número finito (%2, %3, %4)</translation>
    </message>
    <message>
        <source>the file has no faces with three or more distinct corners</source>
        <translation>el archivo no tiene caras con tres o más esquinas distintas</translation>
    </message>
    <message>
        <source>the mesh has too many triangles</source>
        <translation>la malla tiene demasiados triángulos</translation>
    </message>
    <message>
        <source>the file holds more vertices than it declares or than its size allows</source>
        <translation>el archivo contiene más vértices de los que declara o de los que permite su tamaño</translation>
    </message>
    <message>
        <source>unexpected halfedge data</source>
        <translation>datos de semiaristas inesperados</translation>
    </message>
    <message>
        <source>face %1 refers to vertex %2, but the file has %3 vertices</source>
        <translation>la cara %1 se refiere al vértice %2, pero el archivo tiene %3 vértices</translation>
    </message>
    <message>
        <source>the file holds more faces than it declares or than its size allows</source>
        <translation>el archivo contiene más caras de las que declara o de las que permite su tamaño</translation>
    </message>
    <message>
        <source>the file ends in vertex %1 of the %2 its header declares (truncated?)</source>
        <translation>el archivo termina en el vértice %1 de los %2 que declara su cabecera (¿truncado?)</translation>
    </message>
    <message>
        <source>the file ends in face %1 of the %2 its header declares (truncated?)</source>
        <translation>el archivo termina en la cara %1 de las %2 que declara su cabecera (¿truncado?)</translation>
    </message>
    <message>
        <source>the file ends in record %1 of the %2 its header declares (truncated?)</source>
        <translation>el archivo termina en el registro %1 de los %2 que declara su cabecera (¿truncado?)</translation>
    </message>
    <message>
        <source>vertex %1: %2 is not a number</source>
        <translation>vértice %1: %2 no es un número</translation>
    </message>
    <message>
        <source>face %1: %2 is not a number</source>
        <translation>cara %1: %2 no es un número</translation>
    </message>
    <message>
        <source>record %1: %2 is not a number</source>
        <translation>registro %1: %2 no es un número</translation>
    </message>
    <message>
        <source>there is no mesh to write</source>
        <translation>no hay ninguna malla que escribir</translation>
    </message>
    <message>
        <source>cannot pose the mesh: the rig is not valid</source>
        <translation>no se puede poner la malla en pose: el rig no es válido</translation>
    </message>
    <message>
        <source>cannot write this format</source>
        <translation>no se puede escribir este formato</translation>
    </message>
    <message>
        <source>cannot create the file: %1</source>
        <translation>no se puede crear el archivo: %1</translation>
    </message>
    <message>
        <source>not enough memory to write the file</source>
        <translation>no hay memoria suficiente para escribir el archivo</translation>
    </message>
    <message>
        <source>OpenMesh could not write the mesh</source>
        <translation>OpenMesh no pudo escribir la malla</translation>
    </message>
    <message>
        <source>writing failed: %1</source>
        <translation>falló la escritura: %1</translation>
    </message>
    <message>
        <source>not an OFF file: it does not start with “OFF” (it starts with %1)</source>
        <translation>no es un archivo OFF: no empieza por «OFF» (empieza por %1)</translation>
    </message>
    <message>
        <source>only three-dimensional OFF files are supported</source>
        <translation>solo se admiten archivos OFF tridimensionales</translation>
    </message>
    <message>
        <source>the header has no vertex and face counts</source>
        <translation>la cabecera no tiene el número de vértices y caras</translation>
    </message>
    <message>
        <source>the header declares %1 vertices (%2 bytes), but only %3 bytes follow it (truncated?)</source>
        <translation>la cabecera declara %1 vértices (%2 bytes), pero solo la siguen %3 bytes (¿truncado?)</translation>
    </message>
    <message>
        <source>face %1 declares %2 corners, more than the rest of the file holds</source>
        <translation>la cara %1 declara %2 esquinas, más de las que contiene el resto del archivo</translation>
    </message>
    <message>
        <source>the second line must hold the vertex, face and edge counts</source>
        <translation>la segunda línea debe contener el número de vértices, caras y aristas</translation>
    </message>
    <message>
        <source>the header declares %1 vertices and %2 faces, which need at least %3 bytes, but only %4 bytes follow it (truncated?)</source>
        <translation>la cabecera declara %1 vértices y %2 caras, que necesitan al menos %3 bytes, pero solo la siguen %4 bytes (¿truncado?)</translation>
    </message>
    <message>
        <source>face %1: %2 is not a corner count</source>
        <translation>cara %1: %2 no es un número de esquinas</translation>
    </message>
    <message>
        <source>face %1: %2 is not a vertex index</source>
        <translation>cara %1: %2 no es un índice de vértice</translation>
    </message>
    <message>
        <source>not a PLY file: it does not start with “ply” (it starts with %1)</source>
        <translation>no es un archivo PLY: no empieza por «ply» (empieza por %1)</translation>
    </message>
    <message>
        <source>the header has no “end_header” line (truncated?)</source>
        <translation>la cabecera no tiene una línea «end_header» (¿truncado?)</translation>
    </message>
    <message>
        <source>unknown PLY format %1</source>
        <translation>formato PLY desconocido %1</translation>
    </message>
    <message>
        <source>bad element line %1</source>
        <translation>línea de elemento incorrecta %1</translation>
    </message>
    <message>
        <source>property before any element: %1</source>
        <translation>propiedad antes de cualquier elemento: %1</translation>
    </message>
    <message>
        <source>bad property line %1</source>
        <translation>línea de propiedad incorrecta %1</translation>
    </message>
    <message>
        <source>unexpected header line %1</source>
        <translation>línea de cabecera inesperada %1</translation>
    </message>
    <message>
        <source>the header has no “format” line</source>
        <translation>la cabecera no tiene una línea «format»</translation>
    </message>
    <message>
        <source>the header declares %1 “%2” records (%3 bytes), but only %4 bytes follow (truncated?)</source>
        <translation>la cabecera declara %1 registros «%2» (%3 bytes), pero solo siguen %4 bytes (¿truncado?)</translation>
    </message>
    <message>
        <source>record %1 of element “%2”: a list of %3 items, more than the rest of the file holds (truncated?)</source>
        <translation>registro %1 del elemento «%2»: una lista de %3 elementos, más de los que contiene el resto del archivo (¿truncado?)</translation>
    </message>
    <message>
        <source>record %1 of element “%2”: %3 is not a list length the file can hold</source>
        <translation>registro %1 del elemento «%2»: %3 no es una longitud de lista que quepa en el archivo</translation>
    </message>
    <message>
        <source>the file has no faces</source>
        <translation>el archivo no tiene caras</translation>
    </message>
    <message>
        <source>the file has no vertices</source>
        <translation>el archivo no tiene vértices</translation>
    </message>
    <message>
        <source>binary data, not an OBJ text file (it starts with %1)</source>
        <translation>datos binarios, no un archivo de texto OBJ (empieza por %1)</translation>
    </message>
    <message>
        <source>no vertices (“v” lines): this does not look like an OBJ file (it starts with %1)</source>
        <translation>no hay vértices (líneas «v»): no parece un archivo OBJ (empieza por %1)</translation>
    </message>
    <message>
        <source>the file has no triangles</source>
        <translation>el archivo no tiene triángulos</translation>
    </message>
    <message>
        <source>triangle %1 has a coordinate that is not a finite number</source>
        <translation>el triángulo %1 tiene una coordenada que no es un número finito</translation>
    </message>
    <message>
        <source>too short for a binary STL file (%1 bytes, at least 84 needed)</source>
        <translation>demasiado corto para un archivo STL binario (%1 bytes; se necesitan al menos 84)</translation>
    </message>
    <message>
        <source>damaged binary STL file: its header declares %1 triangles (%2 bytes), but the file has %3 bytes</source>
        <translation>archivo STL binario dañado: su cabecera declara %1 triángulos (%2 bytes), pero el archivo tiene %3 bytes</translation>
    </message>
    <message>
        <source>the ASCII STL file has no facets (“outer loop” lines)</source>
        <translation>el archivo STL ASCII no tiene facetas (líneas «outer loop»)</translation>
    </message>
    <message>
        <source>not an OpenMesh file: it does not start with “OM” (it starts with %1)</source>
        <translation>no es un archivo de OpenMesh: no empieza por «OM» (empieza por %1)</translation>
    </message>
    <message>
        <source>unknown OpenMesh mesh type %1</source>
        <translation>tipo de malla de OpenMesh desconocido %1</translation>
    </message>
    <message>
        <source>made by a newer OpenMesh (format %1.%2; this one reads up to %3.%4)</source>
        <translation>creado por un OpenMesh más reciente (formato %1.%2; este lee hasta el %3.%4)</translation>
    </message>
    <message>
        <source>the header declares %1 vertices, %2 faces and %3 edges, more than the %4 bytes of the file can hold</source>
        <translation>la cabecera declara %1 vértices, %2 caras y %3 aristas, más de lo que caben en los %4 bytes del archivo</translation>
    </message>
    <message>
        <source>unsupported format</source>
        <translation>formato no admitido</translation>
    </message>
    <message>
        <source>%1: %2 (ignored)</source>
        <translation>%1: %2 (ignorado)</translation>
    </message>
    <message>
        <source>line %1: %2 needs a value</source>
        <translation>línea %1: %2 necesita un valor</translation>
    </message>
    <message>
        <source>%1: %2 more statements could not be read (ignored)</source>
        <translation>%1: no se han podido leer %2 instrucciones más (ignoradas)</translation>
    </message>
    <message>
        <source>line %1: texture coordinate %2 does not exist (the file has %3; OBJ counts from 1)</source>
        <translation>línea %1: la coordenada de textura %2 no existe (el archivo tiene %3; OBJ cuenta desde 1)</translation>
    </message>
    <message>
        <source>line %1: normal %2 does not exist (the file has %3; OBJ counts from 1)</source>
        <translation>línea %1: la normal %2 no existe (el archivo tiene %3; OBJ cuenta desde 1)</translation>
    </message>
    <message>
        <source>line %1: vertex %2 does not exist (the file has %3 vertices; OBJ counts from 1)</source>
        <translation>línea %1: el vértice %2 no existe (el archivo tiene %3 vértices; OBJ cuenta desde 1)</translation>
    </message>
    <message>
        <source>line %1: %2 needs three coordinates</source>
        <translation>línea %1: %2 necesita tres coordenadas</translation>
    </message>
    <message>
        <source>line %1: too many vertices</source>
        <translation>línea %1: demasiados vértices</translation>
    </message>
    <message>
        <source>line %1: too many normals</source>
        <translation>línea %1: demasiadas normales</translation>
    </message>
    <message>
        <source>line %1: a texture coordinate needs a value</source>
        <translation>línea %1: una coordenada de textura necesita un valor</translation>
    </message>
    <message>
        <source>line %1: too many texture coordinates</source>
        <translation>línea %1: demasiadas coordenadas de textura</translation>
    </message>
    <message>
        <source>line %1: %2 is not a face corner</source>
        <translation>línea %1: %2 no es una esquina de cara</translation>
    </message>
    <message>
        <source>line %1: %2 is not a face corner (a vertex number, optionally /texture/normal numbers)</source>
        <translation>línea %1: %2 no es una esquina de cara (un número de vértice, opcionalmente con números /textura/normal)</translation>
    </message>
    <message>
        <source>line %1: too many faces</source>
        <translation>línea %1: demasiadas caras</translation>
    </message>
    <message>
        <source>bad format line %1</source>
        <translation>línea de formato incorrecta %1</translation>
    </message>
    <message>
        <source>the file ends inside the chunk at byte %1 (truncated?)</source>
        <translation>el archivo termina dentro del fragmento del byte %1 (¿truncado?)</translation>
    </message>
    <message>
        <source>the chunk at byte %1 has %2-dimensional values where OpenMesh reads another size</source>
        <translation>el fragmento del byte %1 tiene valores de %2 dimensiones donde OpenMesh lee otro tamaño</translation>
    </message>
    <message>
        <source>the chunk at byte %1 gives data of elements the file has not read yet</source>
        <translation>el fragmento del byte %1 da datos de elementos que el archivo aún no ha leído</translation>
    </message>
    <message>
        <source>the chunk at byte %1 holds data without a name</source>
        <translation>el fragmento del byte %1 contiene datos sin nombre</translation>
    </message>
    <message>
        <source>damaged property %1 in the chunk at byte %2</source>
        <translation>propiedad %1 dañada en el fragmento del byte %2</translation>
    </message>
    <message>
        <source>the chunk at byte %1 holds a property (%2) Marionette does not read; OpenMesh would check it with an assertion</source>
        <translation>el fragmento del byte %1 contiene una propiedad (%2) que Marionette no lee; OpenMesh la comprobaría con una aserción</translation>
    </message>
    <message>
        <source>damaged group list in the chunk at byte %1</source>
        <translation>lista de grupos dañada en el fragmento del byte %1</translation>
    </message>
    <message>
        <source>material library “%1” not read (%2); its materials get default colours</source>
        <translation>no se ha leído la biblioteca de materiales «%1» (%2); sus materiales reciben colores por defecto</translation>
    </message>
    <message>
        <source>the file is too large</source>
        <translation>el archivo es demasiado grande</translation>
    </message>
    <message>
        <source>group names changed to what MS3D can store: %1</source>
        <translation>nombres de grupo cambiados a lo que MS3D puede guardar: %1</translation>
    </message>
    <message>
        <source>material names changed to what MS3D can store: %1</source>
        <translation>nombres de material cambiados a lo que MS3D puede guardar: %1</translation>
    </message>
    <message>
        <source>line %1: %2 is not what an ASCII STL file has here</source>
        <translation>línea %1: %2 no es lo que tiene aquí un archivo STL ASCII</translation>
    </message>
    <message>
        <source>line %1: three numbers are needed</source>
        <translation>línea %1: se necesitan tres números</translation>
    </message>
    <message>
        <source>line %1: a facet needs at least three vertices</source>
        <translation>línea %1: una faceta necesita al menos tres vértices</translation>
    </message>
    <message>
        <source>line %1: too many facets</source>
        <translation>línea %1: demasiadas facetas</translation>
    </message>
    <message>
        <source>the file ends inside facet %1 (truncated?)</source>
        <translation>el archivo termina dentro de la faceta %1 (¿truncado?)</translation>
    </message>
    <message>
        <source>line %1: %2 is out of range</source>
        <translation>línea %1: %2 está fuera de rango</translation>
    </message>
    <message>
        <source>line %1: %2 is not a number</source>
        <translation>línea %1: %2 no es un número</translation>
    </message>
</context>
<context>
    <name>PlaceAtOrigin</name>
    <message>
        <source>%1: no limb found, kept the scaled template position.</source>
        <translation>%1: no se encontró la extremidad; se mantuvo la posición escalada de la plantilla.</translation>
    </message>
    <message>
        <source>%1: the leg was not found in the mesh; its template pose was kept.</source>
        <translation>%1: la pierna no se encontró en la malla; se mantuvo la pose de la plantilla.</translation>
    </message>
    <message>
        <source>%1: leg spread %2° from straight down.</source>
        <translation>%1: pierna abierta %2° respecto a la vertical.</translation>
    </message>
    <message>
        <source>%1: the arm was not found in the mesh; its template pose was kept.</source>
        <translation>%1: el brazo no se encontró en la malla; se mantuvo la pose de la plantilla.</translation>
    </message>
    <message>
        <source>%1: arm raised %2° from hanging (0° = I-pose, 90° = T-pose).</source>
        <translation>%1: brazo levantado %2° desde la posición colgante (0° = pose en I, 90° = pose en T).</translation>
    </message>
    <message>
        <source>%1: the upper arm touches the trunk; the shoulder keeps its template position.</source>
        <translation>%1: el brazo toca el tronco; el hombro mantiene la posición de la plantilla.</translation>
    </message>
    <message>
        <source>The mesh is not aligned with its coordinate axes: its principal axes were used.</source>
        <translation>La malla no está alineada con sus ejes de coordenadas: se usaron sus ejes principales.</translation>
    </message>
    <message>
        <source>Up direction from the footprint size (no clear two legs / one head).</source>
        <translation>Dirección hacia arriba según el tamaño de la huella (no se distinguen con claridad dos piernas y una cabeza).</translation>
    </message>
    <message>
        <source>No clear front from the feet: the mesh&apos;s own facing direction was kept.</source>
        <translation>Los pies no indican con claridad el frente: se mantuvo la orientación propia de la malla.</translation>
    </message>
    <message>
        <source>The mesh has no triangles.</source>
        <translation>La malla no tiene triángulos.</translation>
    </message>
    <message>
        <source>The template height must be a positive number of metres.</source>
        <translation>La altura de la plantilla debe ser un número positivo de metros.</translation>
    </message>
    <message>
        <source>The mesh has a vertex with a coordinate that is not a finite number.</source>
        <translation>La malla tiene un vértice con una coordenada que no es un número finito.</translation>
    </message>
    <message>
        <source>The mesh is flat or a single point: it has no height.</source>
        <translation>La malla es plana o un solo punto: no tiene altura.</translation>
    </message>
    <message>
        <source>Up is the mesh&apos;s %1 direction, front its %2 direction.</source>
        <translation>Arriba es la dirección %1 de la malla y el frente su dirección %2.</translation>
    </message>
    <message>
        <source>Scaled by %1 to a height of %2 m.</source>
        <translation>Escalado por %1 hasta una altura de %2 m.</translation>
    </message>
    <message>
        <source>The mesh is mirror-symmetric across x = 0: the left side was fitted and mirrored onto the right.</source>
        <translation>La malla es simétrica respecto a x = 0: se ha ajustado el lado izquierdo y se ha reflejado en el derecho.</translation>
    </message>
</context>
<context>
    <name>PoseCommand</name>
    <message>
        <source>marionette-cli pose: the skinned mesh of a rigged model in a pose. Each joint&apos;s pose angles apply after its rest rotation: L = T(offset)·R(rest)·R(pose).</source>
        <translation>marionette-cli pose: la malla deformada de un modelo con esqueleto en una pose. Los ángulos de pose de cada articulación se aplican después de su rotación de reposo: L = T(offset)·R(rest)·R(pose).</translation>
    </message>
    <message>
        <source>Rigged model (.ms3d).</source>
        <translation>Modelo con esqueleto (.ms3d).</translation>
    </message>
    <message>
        <source>Posed mesh to write (%1).</source>
        <translation>Malla en pose de salida (%1).</translation>
    </message>
    <message>
        <source>Joint angles in degrees (POSE.json, as for fk); joints not named stay at rest.</source>
        <translation>Ángulos de las articulaciones en grados (POSE.json, como en fk); las articulaciones no nombradas permanecen en reposo.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>Clamp the angles to the joints&apos; limits first.</source>
        <translation>Restringe primero los ángulos a los límites de las articulaciones.</translation>
    </message>
    <message>
        <source>pose writes a mesh (%1), not a project file</source>
        <translation>pose escribe una malla (%1), no un archivo de proyecto</translation>
    </message>
    <message>
        <source>the file has no rig (no joints) to pose</source>
        <translation>el archivo no tiene esqueleto (no hay articulaciones) al que aplicar la pose</translation>
    </message>
    <message>
        <source>A random pose within the joints&apos; limits instead of --pose (seeded).</source>
        <translation>Una pose aleatoria dentro de los límites de las articulaciones en lugar de --pose (con semilla).</translation>
    </message>
    <message>
        <source>Seed of --random (default 1).</source>
        <translation>Semilla de --random (por defecto 1).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Also write the pose used (POSE.json, degrees).</source>
        <translation>Escribe también la pose usada (POSE.json, grados).</translation>
    </message>
    <message>
        <source>marionette-cli pose IN OUT --pose POSE.json [--clamp] | --random [--seed N] [--save-pose POSE.json]</source>
        <translation>marionette-cli pose IN OUT --pose POSE.json [--clamp] | --random [--seed N] [--save-pose POSE.json]</translation>
    </message>
    <message>
        <source>give either --pose or --random</source>
        <translation>indique --pose o --random</translation>
    </message>
    <message>
        <source>--seed takes a whole number of 0 or more, with --random</source>
        <translation>--seed admite un número entero de 0 o más, con --random</translation>
    </message>
    <message>
        <source>its folder does not exist</source>
        <translation>su carpeta no existe</translation>
    </message>
</context>
<context>
    <name>PoseFile</name>
    <message>
        <source>not JSON: %1 at offset %2</source>
        <translation>no es JSON: %1 en la posición %2</translation>
    </message>
    <message>
        <source>expected a JSON object with an &quot;angles_deg&quot; object</source>
        <translation>se esperaba un objeto JSON con un objeto &quot;angles_deg&quot;</translation>
    </message>
    <message>
        <source>unknown joint &apos;%1&apos;</source>
        <translation>articulación desconocida &apos;%1&apos;</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: angles must be 1 to 3 numbers (degrees)</source>
        <translation>articulación &apos;%1&apos;: los ángulos deben ser de 1 a 3 números (grados)</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: an angle is not a finite number</source>
        <translation>articulación &apos;%1&apos;: un ángulo no es un número finito</translation>
    </message>
</context>
<context>
    <name>PoseJson</name>
    <message>
        <source>expected a JSON object with an &quot;angles_deg&quot; object</source>
        <translation>se esperaba un objeto JSON con un objeto &quot;angles_deg&quot;</translation>
    </message>
    <message>
        <source>&apos;angles_deg&apos; is missing or not an object</source>
        <translation>falta &apos;angles_deg&apos; o no es un objeto</translation>
    </message>
    <message>
        <source>unknown joint &apos;%1&apos;</source>
        <translation>articulación desconocida &apos;%1&apos;</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: angles must be 1 to 3 numbers (degrees)</source>
        <translation>articulación &apos;%1&apos;: los ángulos deben ser de 1 a 3 números (grados)</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: an angle is not a finite number</source>
        <translation>articulación &apos;%1&apos;: un ángulo no es un número finito</translation>
    </message>
</context>
<context>
    <name>ReachCommand</name>
    <message>
        <source>marionette-cli reach: the reach envelope of a joint: where random poses of the joints above it, within their limits, put it.</source>
        <translation>marionette-cli reach: la envolvente de alcance de una articulación: dónde la colocan las poses aleatorias de las articulaciones que tiene por encima, dentro de sus límites.</translation>
    </message>
    <message>
        <source>Skeleton (SKEL.json) or rigged model (.ms3d).</source>
        <translation>Esqueleto (SKEL.json) o modelo con esqueleto (.ms3d).</translation>
    </message>
    <message>
        <source>Point cloud to write (.ply).</source>
        <translation>Nube de puntos de salida (.ply).</translation>
    </message>
    <message>
        <source>Joint whose reach is sampled.</source>
        <translation>Articulación cuyo alcance se muestrea.</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>articulación</translation>
    </message>
    <message>
        <source>Number of random poses (1 to 10000000).</source>
        <translation>Número de poses aleatorias (de 1 a 10000000).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Number of joints above the effector that move (default: up to the first pinned joint or the root).</source>
        <translation>Número de articulaciones por encima del efector que se mueven (por defecto: hasta la primera articulación fijada o la raíz).</translation>
    </message>
    <message>
        <source>Joint that stays where it is (repeat, or commas).</source>
        <translation>Articulación que se queda donde está (repítalo o use comas).</translation>
    </message>
    <message>
        <source>Random seed (default 1).</source>
        <translation>Semilla aleatoria (por defecto 1).</translation>
    </message>
    <message>
        <source>Pose of the joints that do not move (POSE.json).</source>
        <translation>Pose de las articulaciones que no se mueven (POSE.json).</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>Also write the voxel hull&apos;s surface (a mesh file).</source>
        <translation>Escribe también la superficie de la envolvente de vóxeles (un archivo de malla).</translation>
    </message>
    <message>
        <source>Voxel size of the hull in model units (default: 1/40 of the cloud&apos;s extent).</source>
        <translation>Tamaño de vóxel de la envolvente en unidades del modelo (por defecto: 1/40 de la extensión de la nube).</translation>
    </message>
    <message>
        <source>size</source>
        <translation>tamaño</translation>
    </message>
    <message>
        <source>marionette-cli reach IN --effector J --samples N OUT.ply [--chain N] [--pin J…] [--seed S] [--hull HULL.obj [--voxel SIZE]]</source>
        <translation>marionette-cli reach IN --effector J --samples N OUT.ply [--chain N] [--pin J…] [--seed S] [--hull HULL.obj [--voxel SIZE]]</translation>
    </message>
    <message>
        <source>--effector and --samples are required</source>
        <translation>--effector y --samples son obligatorios</translation>
    </message>
    <message>
        <source>--samples must be a whole number from 1 to 10000000</source>
        <translation>--samples debe ser un número entero de 1 a 10000000</translation>
    </message>
    <message>
        <source>--chain must be a whole number of 1 or more</source>
        <translation>--chain debe ser un número entero de 1 o más</translation>
    </message>
    <message>
        <source>--seed must be a whole number of 0 or more</source>
        <translation>--seed debe ser un número entero de 0 o más</translation>
    </message>
    <message>
        <source>--voxel must be a positive size, with --hull</source>
        <translation>--voxel debe ser un tamaño positivo, con --hull</translation>
    </message>
    <message>
        <source>OUT must be a .ply file</source>
        <translation>OUT debe ser un archivo .ply</translation>
    </message>
    <message>
        <source>--hull must be a mesh file</source>
        <translation>--hull debe ser un archivo de malla</translation>
    </message>
    <message>
        <source>no joint &apos;%1&apos;</source>
        <translation>no existe la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>no joint can move &apos;%1&apos; (it is a root, or the pins block every joint above it)</source>
        <translation>ninguna articulación puede mover &apos;%1&apos; (es una raíz, o las fijaciones bloquean todas las articulaciones que tiene por encima)</translation>
    </message>
</context>
<context>
    <name>RegularFile</name>
    <message>
        <source>the file does not exist</source>
        <translation>el archivo no existe</translation>
    </message>
    <message>
        <source>this is a folder, not a file</source>
        <translation>es una carpeta, no un archivo</translation>
    </message>
    <message>
        <source>this is a device, not a file</source>
        <translation>es un dispositivo, no un archivo</translation>
    </message>
    <message>
        <source>this is a named pipe (FIFO), not a file</source>
        <translation>es una tubería con nombre (FIFO), no un archivo</translation>
    </message>
    <message>
        <source>this is a socket, not a file</source>
        <translation>es un socket, no un archivo</translation>
    </message>
    <message>
        <source>this is not a file that can be read</source>
        <translation>no es un archivo que se pueda leer</translation>
    </message>
    <message>
        <source>cannot open the file: %1</source>
        <translation>no se puede abrir el archivo: %1</translation>
    </message>
    <message>
        <source>the file is too large (%1 bytes; at most %2)</source>
        <translation>el archivo es demasiado grande (%1 bytes; como mucho %2)</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>no se puede leer el archivo: %1</translation>
    </message>
</context>
<context>
    <name>RigCommand</name>
    <message>
        <source>marionette-cli rig: places the mesh at the H-Anim origin (feet on y = 0, +Y up, facing +Z) and fits an H-Anim template&apos;s joints to it. An .ms3d OUT keeps the rig; a mesh format gets the placed mesh only.</source>
        <translation>marionette-cli rig: coloca la malla en el origen H-Anim (pies en y = 0, +Y hacia arriba, mirando hacia +Z) y le ajusta las articulaciones de una plantilla H-Anim. Un OUT .ms3d conserva el esqueleto; un formato de malla solo recibe la malla colocada.</translation>
    </message>
    <message>
        <source>Model to rig (%1).</source>
        <translation>Modelo al que aplicar el esqueleto (%1).</translation>
    </message>
    <message>
        <source>File to write (%1).</source>
        <translation>Archivo de salida (%1).</translation>
    </message>
    <message>
        <source>H-Anim template: %1.</source>
        <translation>Plantilla H-Anim: %1.</translation>
    </message>
    <message>
        <source>id</source>
        <translation>id</translation>
    </message>
    <message>
        <source>Scale the mesh so that it is as tall as the template&apos;s figure (metres).</source>
        <translation>Escala la malla para que tenga la misma altura que la figura de la plantilla (metros).</translation>
    </message>
    <message>
        <source>Scale the mesh so that it is this many metres tall (implies --scale-to-metres).</source>
        <translation>Escala la malla para que mida esta altura en metros (implica --scale-to-metres).</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>metros</translation>
    </message>
    <message>
        <source>marionette-cli rig IN OUT --template %1 [--scale-to-metres] [--height METRES]</source>
        <translation>marionette-cli rig IN OUT --template %1 [--scale-to-metres] [--height METRES]</translation>
    </message>
    <message>
        <source>--template is required</source>
        <translation>--template es obligatorio</translation>
    </message>
    <message>
        <source>unknown template &apos;%1&apos; (choose %2)</source>
        <translation>plantilla desconocida &apos;%1&apos; (elija entre %2)</translation>
    </message>
    <message>
        <source>--height must be a positive number of metres, not &apos;%1&apos;</source>
        <translation>--height debe ser un número positivo de metros, no &apos;%1&apos;</translation>
    </message>
    <message>
        <source>there is no mesh to rig</source>
        <translation>no hay ninguna malla a la que aplicar el esqueleto</translation>
    </message>
    <message numerus="yes">
        <source>its rig (%n joints) is replaced by the template; its skin weights and keys are dropped</source>
        <translation>
            <numerusform>su esqueleto (%n articulación) se sustituye por la plantilla; se descartan sus pesos de piel y sus claves</numerusform>
            <numerusform>su esqueleto (%n articulaciones) se sustituye por la plantilla; se descartan sus pesos de piel y sus claves</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot place the mesh: %1</source>
        <translation>no se puede colocar la malla: %1</translation>
    </message>
</context>
<context>
    <name>RomCommand</name>
    <message>
        <source>marionette-cli rom: a range-of-motion sweep of one joint (minimum to maximum and back) written as posed meshes.</source>
        <translation>marionette-cli rom: barrido del rango de movimiento de una articulación (del mínimo al máximo y vuelta) escrito como mallas en pose.</translation>
    </message>
    <message>
        <source>Rigged model (.ms3d).</source>
        <translation>Modelo con esqueleto (.ms3d).</translation>
    </message>
    <message>
        <source>Folder for the posed meshes (created if missing).</source>
        <translation>Carpeta para las mallas en pose (se crea si no existe).</translation>
    </message>
    <message>
        <source>Joint to sweep.</source>
        <translation>Articulación que barrer.</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>articulación</translation>
    </message>
    <message>
        <source>Motion: x, y or z (Euler box; a hinge&apos;s angle is x), or swing-u, swing-v or twist (swing-twist limits).</source>
        <translation>Movimiento: x, y o z (caja de Euler; el ángulo de una bisagra es x), o swing-u, swing-v o twist (límites swing-twist).</translation>
    </message>
    <message>
        <source>axis</source>
        <translation>eje</translation>
    </message>
    <message>
        <source>Samples from minimum to maximum (2 or more).</source>
        <translation>Muestras del mínimo al máximo (2 o más).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Pose of the other joints (POSE.json); default: rest.</source>
        <translation>Pose de las demás articulaciones (POSE.json); por defecto: reposo.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>archivo</translation>
    </message>
    <message>
        <source>Mesh format of the files (default obj).</source>
        <translation>Formato de malla de los archivos (por defecto obj).</translation>
    </message>
    <message>
        <source>ext</source>
        <translation>ext</translation>
    </message>
    <message>
        <source>marionette-cli rom IN --joint J --axis x|y|z --steps N OUTDIR</source>
        <translation>marionette-cli rom IN --joint J --axis x|y|z --steps N OUTDIR</translation>
    </message>
    <message>
        <source>--joint, --axis and --steps are required</source>
        <translation>--joint, --axis y --steps son obligatorios</translation>
    </message>
    <message>
        <source>unknown axis &apos;%1&apos;</source>
        <translation>eje desconocido &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--steps must be a whole number from 2 to 10000</source>
        <translation>--steps debe ser un número entero de 2 a 10000</translation>
    </message>
    <message>
        <source>--format must be a mesh format</source>
        <translation>--format debe ser un formato de malla</translation>
    </message>
    <message>
        <source>the file has no rig (no joints) to pose</source>
        <translation>el archivo no tiene esqueleto (no hay articulaciones) al que aplicar la pose</translation>
    </message>
    <message>
        <source>no joint &apos;%1&apos;</source>
        <translation>no existe la articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--steps must be 2 or more</source>
        <translation>--steps debe ser 2 o más</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; (%2, %3 limits) has no %4 motion</source>
        <translation>la articulación &apos;%1&apos; (%2, límites %3) no tiene movimiento %4</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;: the %2 motion is locked</source>
        <translation>articulación &apos;%1&apos;: el movimiento %2 está bloqueado</translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>no se puede crear la carpeta</translation>
    </message>
</context>
<context>
    <name>ScreenshotRenderer</name>
    <message>
        <source>the views did not render (no frame in time)</source>
        <translation>las vistas no se han representado (ningún fotograma a tiempo)</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>no se puede escribir %1</translation>
    </message>
    <message>
        <source>the window was never shown</source>
        <translation>la ventana no llegó a mostrarse</translation>
    </message>
    <message>
        <source>the views were never shown</source>
        <translation>las vistas no llegaron a mostrarse</translation>
    </message>
    <message>
        <source>%1 has no joint called %2</source>
        <translation>%1 no tiene ninguna articulación llamada %2</translation>
    </message>
    <message>
        <source>the sample humanoid</source>
        <translation>el humanoide de ejemplo</translation>
    </message>
</context>
<context>
    <name>SkeletonJson</name>
    <message>
        <source>joint #%1</source>
        <translation>articulación #%1</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos;</source>
        <translation>articulación &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1: &apos;limits_deg&apos; must be an object like {&quot;x&quot;: [min, max]}</source>
        <translation>%1: &apos;limits_deg&apos; debe ser un objeto como {&quot;x&quot;: [min, max]}</translation>
    </message>
    <message>
        <source>%1: &apos;limits_deg.%2&apos; must be [min, max] in degrees</source>
        <translation>%1: &apos;limits_deg.%2&apos; debe ser [min, max] en grados</translation>
    </message>
    <message>
        <source>%1: &apos;limits_deg.%2&apos; is not a finite number</source>
        <translation>%1: &apos;limits_deg.%2&apos; no es un número finito</translation>
    </message>
    <message>
        <source>%1: &apos;limits_deg.%2&apos; [%3, %4] is beyond ±360 degrees</source>
        <translation>%1: &apos;limits_deg.%2&apos; [%3, %4] supera ±360 grados</translation>
    </message>
    <message>
        <source>%1: &apos;limits_deg.%2&apos; min %3 is greater than max %4</source>
        <translation>%1: &apos;limits_deg.%2&apos;: el mínimo %3 es mayor que el máximo %4</translation>
    </message>
    <message>
        <source>joint #%1: not an object</source>
        <translation>articulación #%1: no es un objeto</translation>
    </message>
    <message>
        <source>joint #%1: &apos;name&apos; is missing or not a string</source>
        <translation>articulación #%1: falta &apos;name&apos; o no es una cadena</translation>
    </message>
    <message>
        <source>%1: &apos;parent&apos; is empty (use null for a root)</source>
        <translation>%1: &apos;parent&apos; está vacío (use null para una raíz)</translation>
    </message>
    <message>
        <source>%1: &apos;parent&apos; must be a joint name or null</source>
        <translation>%1: &apos;parent&apos; debe ser un nombre de articulación o null</translation>
    </message>
    <message>
        <source>%1: &apos;offset&apos; must be an array of 3 numbers (metres)</source>
        <translation>%1: &apos;offset&apos; debe ser un array de 3 números (metros)</translation>
    </message>
    <message>
        <source>%1: &apos;rest_rotation_deg&apos; must be an array of 3 numbers (degrees)</source>
        <translation>%1: &apos;rest_rotation_deg&apos; debe ser un array de 3 números (grados)</translation>
    </message>
    <message>
        <source>%1: &apos;type&apos; must be a string: ball, hinge or fixed</source>
        <translation>%1: &apos;type&apos; debe ser una cadena: ball, hinge o fixed</translation>
    </message>
    <message>
        <source>%1: unknown type &apos;%2&apos; (expected ball, hinge or fixed)</source>
        <translation>%1: tipo desconocido &apos;%2&apos; (se esperaba ball, hinge o fixed)</translation>
    </message>
    <message>
        <source>%1: &apos;axis&apos; must be an array of 3 numbers</source>
        <translation>%1: &apos;axis&apos; debe ser un array de 3 números</translation>
    </message>
    <message>
        <source>expected a JSON object with a &quot;joints&quot; array</source>
        <translation>se esperaba un objeto JSON con un array &quot;joints&quot;</translation>
    </message>
    <message>
        <source>&apos;joints&apos; is missing or not an array</source>
        <translation>falta &apos;joints&apos; o no es un array</translation>
    </message>
    <message>
        <source>%1: empty name</source>
        <translation>%1: nombre vacío</translation>
    </message>
    <message>
        <source>%1: duplicate name (also joint #%2)</source>
        <translation>%1: nombre duplicado (también la articulación #%2)</translation>
    </message>
    <message>
        <source>%1: unknown parent &apos;%2&apos;</source>
        <translation>%1: padre desconocido &apos;%2&apos;</translation>
    </message>
    <message>
        <source>%1: cycle in the parent chain (%2)</source>
        <translation>%1: ciclo en la cadena de padres (%2)</translation>
    </message>
    <message>
        <source>%1: a value is not finite (%2)</source>
        <translation>%1: un valor no es finito (%2)</translation>
    </message>
    <message>
        <source>%1: hinge axis has zero length</source>
        <translation>%1: el eje de la bisagra tiene longitud cero</translation>
    </message>
    <message>
        <source>%1: invalid limits (%2)</source>
        <translation>%1: límites no válidos (%2)</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; must be an array of names from: %3</source>
        <translation>%1: &apos;%2&apos; debe ser un array de nombres de entre: %3</translation>
    </message>
    <message>
        <source>%1: &apos;swing_twist&apos; must be an object</source>
        <translation>%1: &apos;swing_twist&apos; debe ser un objeto</translation>
    </message>
    <message>
        <source>%1: &apos;swing_twist.twist_axis&apos; must be 3 numbers, not all zero (the bone&apos;s direction)</source>
        <translation>%1: &apos;swing_twist.twist_axis&apos; deben ser 3 números, no todos cero (la dirección del hueso)</translation>
    </message>
    <message>
        <source>%1: &apos;swing_twist.swing_axis&apos; must be 3 numbers not along the twist axis</source>
        <translation>%1: &apos;swing_twist.swing_axis&apos; deben ser 3 números que no vayan en la dirección del eje de torsión</translation>
    </message>
    <message>
        <source>%1: &apos;swing_twist.twist_deg&apos; must be [min, max] with -180 &lt;= min &lt;= max &lt;= 180</source>
        <translation>%1: &apos;swing_twist.twist_deg&apos; debe ser [min, max] con -180 &lt;= min &lt;= max &lt;= 180</translation>
    </message>
    <message>
        <source>%1: &apos;swing_twist.swing_deg&apos; must be 4 half-angles (towards +u, +v, -u, -v) or one, each from 0 to 180 degrees</source>
        <translation>%1: &apos;swing_twist.swing_deg&apos; deben ser 4 semiángulos (hacia +u, +v, -u, -v) o uno, cada uno de 0 a 180 grados</translation>
    </message>
    <message>
        <source>%1: &apos;limit_mode&apos; must be euler_box or swing_twist</source>
        <translation>%1: &apos;limit_mode&apos; debe ser euler_box o swing_twist</translation>
    </message>
    <message>
        <source>%1: &apos;limit_mode&apos; swing_twist needs a &apos;swing_twist&apos; object</source>
        <translation>%1: &apos;limit_mode&apos; swing_twist necesita un objeto &apos;swing_twist&apos;</translation>
    </message>
</context>
<context>
    <name>UndoCommands</name>
    <message>
        <source>%1 (mirrored)</source>
        <translation>%1 (reflejado)</translation>
    </message>
    <message>
        <source>Add joint %1</source>
        <translation>Añadir articulación %1</translation>
    </message>
    <message>
        <source>The parent of the new joint does not exist.</source>
        <translation>El padre de la nueva articulación no existe.</translation>
    </message>
    <message>
        <source>The position of the new joint is not a finite number.</source>
        <translation>La posición de la nueva articulación no es un número finito.</translation>
    </message>
    <message>
        <source>The joint could not be added.</source>
        <translation>No se pudo añadir la articulación.</translation>
    </message>
    <message>
        <source>Add reference image %1</source>
        <translation>Añadir imagen de referencia %1</translation>
    </message>
    <message>
        <source>The document already has this reference image.</source>
        <translation>El documento ya tiene esta imagen de referencia.</translation>
    </message>
    <message>
        <source>%1 is not an image Marionette can read.</source>
        <translation>%1 no es una imagen que Marionette pueda leer.</translation>
    </message>
    <message>
        <source>Import mesh %1</source>
        <translation>Importar malla %1</translation>
    </message>
    <message>
        <source>%1 contains no triangles.</source>
        <translation>%1 no contiene triángulos.</translation>
    </message>
    <message>
        <source>The joint to move does not exist.</source>
        <translation>La articulación que mover no existe.</translation>
    </message>
    <message>
        <source>The new position of joint %1 is not a finite number.</source>
        <translation>La nueva posición de la articulación %1 no es un número finito.</translation>
    </message>
    <message>
        <source>Move joint %1</source>
        <translation>Mover articulación %1</translation>
    </message>
    <message>
        <source>The joint to remove does not exist.</source>
        <translation>La articulación que eliminar no existe.</translation>
    </message>
    <message>
        <source>Remove joint %1</source>
        <translation>Eliminar articulación %1</translation>
    </message>
    <message>
        <source>Remove reference image %1</source>
        <translation>Quitar imagen de referencia %1</translation>
    </message>
    <message>
        <source>The reference image to remove does not exist.</source>
        <translation>La imagen de referencia que quitar no existe.</translation>
    </message>
    <message>
        <source>A joint name cannot be empty.</source>
        <translation>El nombre de una articulación no puede estar vacío.</translation>
    </message>
    <message>
        <source>The joint name &apos;%1&apos; contains characters that MS3D files cannot store (only Latin-1 letters, digits and signs are allowed).</source>
        <translation>El nombre de articulación &apos;%1&apos; contiene caracteres que los archivos MS3D no pueden guardar (solo se permiten letras, dígitos y signos Latin-1).</translation>
    </message>
    <message>
        <source>The joint name &apos;%1&apos; has %2 characters; MS3D files allow at most %3.</source>
        <translation>El nombre de articulación &apos;%1&apos; tiene %2 caracteres; los archivos MS3D permiten como mucho %3.</translation>
    </message>
    <message>
        <source>Another joint is already called &apos;%1&apos;.</source>
        <translation>Ya hay otra articulación llamada &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>The joint to rename does not exist.</source>
        <translation>La articulación que renombrar no existe.</translation>
    </message>
    <message>
        <source>Rename joint %1 to %2</source>
        <translation>Renombrar articulación %1 a %2</translation>
    </message>
    <message>
        <source>The new parent joint does not exist.</source>
        <translation>La nueva articulación padre no existe.</translation>
    </message>
    <message>
        <source>A joint cannot be its own parent.</source>
        <translation>Una articulación no puede ser su propio padre.</translation>
    </message>
    <message>
        <source>%1 cannot become the parent of %2: it is below %2 in the hierarchy.</source>
        <translation>%1 no puede ser el padre de %2: está por debajo de %2 en la jerarquía.</translation>
    </message>
    <message>
        <source>Move joint %1 under %2</source>
        <translation>Mover la articulación %1 bajo %2</translation>
    </message>
    <message>
        <source>Make joint %1 a root</source>
        <translation>Hacer raíz la articulación %1</translation>
    </message>
    <message>
        <source>X axis</source>
        <translation>eje X</translation>
    </message>
    <message>
        <source>Y axis</source>
        <translation>eje Y</translation>
    </message>
    <message>
        <source>Z axis</source>
        <translation>eje Z</translation>
    </message>
    <message>
        <source>%1: the limits must be numbers.</source>
        <translation>%1: los límites deben ser números.</translation>
    </message>
    <message>
        <source>%1: limits must lie between -360° and 360° (they are %2° and %3°).</source>
        <translation>%1: los límites deben estar entre -360° y 360° (son %2° y %3°).</translation>
    </message>
    <message>
        <source>%1: the minimum (%2°) is greater than the maximum (%3°).</source>
        <translation>%1: el mínimo (%2°) es mayor que el máximo (%3°).</translation>
    </message>
    <message>
        <source>The joint to limit does not exist.</source>
        <translation>La articulación que limitar no existe.</translation>
    </message>
    <message>
        <source>Set limits of %1</source>
        <translation>Fijar los límites de %1</translation>
    </message>
    <message>
        <source>The joint to edit does not exist.</source>
        <translation>La articulación que editar no existe.</translation>
    </message>
    <message>
        <source>Unknown joint type.</source>
        <translation>Tipo de articulación desconocido.</translation>
    </message>
    <message>
        <source>The hinge axis of %1 must be a non-zero finite direction.</source>
        <translation>El eje de la bisagra de %1 debe ser una dirección finita no nula.</translation>
    </message>
    <message>
        <source>The colour components of %1 must lie between 0 and 1.</source>
        <translation>Las componentes del color de %1 deben estar entre 0 y 1.</translation>
    </message>
    <message>
        <source>Joint %1 already plays the H-Anim joint %2.</source>
        <translation>La articulación %1 ya hace de la articulación H-Anim %2.</translation>
    </message>
    <message>
        <source>Edit joint %1</source>
        <translation>Editar articulación %1</translation>
    </message>
    <message>
        <source>The old and new values describe different joints.</source>
        <translation>Los valores antiguos y nuevos describen articulaciones distintas.</translation>
    </message>
    <message>
        <source>The joint to pose does not exist.</source>
        <translation>La articulación que poner en pose no existe.</translation>
    </message>
    <message>
        <source>The pose angles of %1 are not finite numbers.</source>
        <translation>Los ángulos de pose de %1 no son números finitos.</translation>
    </message>
    <message>
        <source>Pose %1</source>
        <translation>Poner en pose %1</translation>
    </message>
    <message>
        <source>The width of a reference image must be positive.</source>
        <translation>El ancho de una imagen de referencia debe ser positivo.</translation>
    </message>
    <message>
        <source>The opacity of a reference image must lie between 0 and 1.</source>
        <translation>La opacidad de una imagen de referencia debe estar entre 0 y 1.</translation>
    </message>
    <message>
        <source>The position of a reference image must be finite numbers.</source>
        <translation>La posición de una imagen de referencia deben ser números finitos.</translation>
    </message>
    <message>
        <source>Unknown reference view.</source>
        <translation>Vista de referencia desconocida.</translation>
    </message>
    <message>
        <source>Edit reference image %1</source>
        <translation>Editar imagen de referencia %1</translation>
    </message>
    <message>
        <source>The reference image to edit does not exist.</source>
        <translation>La imagen de referencia que editar no existe.</translation>
    </message>
    <message>
        <source>The reference image %1 is locked.</source>
        <translation>La imagen de referencia %1 está bloqueada.</translation>
    </message>
    <message>
        <source>The joint to rotate does not exist.</source>
        <translation>La articulación que rotar no existe.</translation>
    </message>
    <message>
        <source>Set rest rotation of %1</source>
        <translation>Fijar la rotación de reposo de %1</translation>
    </message>
    <message>
        <source>The rest rotation of %1 is not a finite number.</source>
        <translation>La rotación de reposo de %1 no es un número finito.</translation>
    </message>
    <message>
        <source>Weights must be numbers between 0 and 1.</source>
        <translation>Los pesos deben ser números entre 0 y 1.</translation>
    </message>
    <message>
        <source>The weights of a vertex must fill their slots in order.</source>
        <translation>Los pesos de un vértice deben ocupar sus huecos en orden.</translation>
    </message>
    <message>
        <source>A weight refers to a joint that does not exist.</source>
        <translation>Un peso se refiere a una articulación que no existe.</translation>
    </message>
    <message>
        <source>The weights of a vertex must add up to 1 (they add up to %1).</source>
        <translation>Los pesos de un vértice deben sumar 1 (suman %1).</translation>
    </message>
    <message>
        <source>Each vertex needs exactly one set of weights.</source>
        <translation>Cada vértice necesita exactamente un conjunto de pesos.</translation>
    </message>
    <message>
        <source>Vertex %1 does not exist.</source>
        <translation>El vértice %1 no existe.</translation>
    </message>
    <message>
        <source>Paint weights</source>
        <translation>Pintar pesos</translation>
    </message>
    <message>
        <source>Set weights</source>
        <translation>Fijar pesos</translation>
    </message>
    <message>
        <source>Apply H-Anim template %1</source>
        <translation>Aplicar plantilla H-Anim %1</translation>
    </message>
    <message>
        <source>The H-Anim template has no joints.</source>
        <translation>La plantilla H-Anim no tiene articulaciones.</translation>
    </message>
    <message>
        <source>Place at origin (H-Anim)</source>
        <translation>Colocar en el origen (H-Anim)</translation>
    </message>
    <message>
        <source>The mesh could not be placed.</source>
        <translation>No se pudo colocar la malla.</translation>
    </message>
    <message>
        <source>The placement transform is not finite.</source>
        <translation>La transformación de colocación no es finita.</translation>
    </message>
    <message>
        <source>The fitted rig does not belong to this document.</source>
        <translation>El rig ajustado no pertenece a este documento.</translation>
    </message>
    <message>
        <source>Finish the current drag or stroke first.</source>
        <translation>Termine antes el arrastre o el trazo actual.</translation>
    </message>
    <message>
        <source>Edit mesh</source>
        <translation>Editar malla</translation>
    </message>
    <message>
        <source>The edit was computed for another version of the mesh.</source>
        <translation>La edición se calculó para otra versión de la malla.</translation>
    </message>
    <message>
        <source>Make the project fit MS3D</source>
        <translation>Adaptar el proyecto a MS3D</translation>
    </message>
    <message>
        <source>The MS3D fix was planned for another version of the project.</source>
        <translation>La corrección para MS3D se planificó para otra versión del proyecto.</translation>
    </message>
    <message>
        <source>The frame rate must be at least 1 and the frames must be numbers.</source>
        <translation>La frecuencia de fotogramas debe ser al menos 1 y los fotogramas deben ser números.</translation>
    </message>
    <message>
        <source>An animation key is not a finite number.</source>
        <translation>Una clave de animación no es un número finito.</translation>
    </message>
    <message>
        <source>Pose &apos;%1&apos; needs a unique name and a frame of 1 or more.</source>
        <translation>La pose &apos;%1&apos; necesita un nombre único y un fotograma de 1 o más.</translation>
    </message>
    <message>
        <source>Swing-twist: the twist axis must be a unit vector.</source>
        <translation>Swing-twist: el eje de torsión debe ser un vector unitario.</translation>
    </message>
    <message>
        <source>Swing-twist: the swing axis must be a unit vector perpendicular to the twist axis.</source>
        <translation>Swing-twist: el eje de balanceo debe ser un vector unitario perpendicular al eje de torsión.</translation>
    </message>
    <message>
        <source>Swing-twist: the swing half-angles must lie between 0° and 180°.</source>
        <translation>Swing-twist: los semiángulos de balanceo deben estar entre 0° y 180°.</translation>
    </message>
    <message>
        <source>Swing-twist: the twist limits must be numbers.</source>
        <translation>Swing-twist: los límites de torsión deben ser números.</translation>
    </message>
    <message>
        <source>Swing-twist: the twist minimum (%1°) is greater than the maximum (%2°).</source>
        <translation>Swing-twist: el mínimo de torsión (%1°) es mayor que el máximo (%2°).</translation>
    </message>
    <message>
        <source>Swing-twist: the twist limits must lie between -180° and 180° (they are %1° and %2°).</source>
        <translation>Swing-twist: los límites de torsión deben estar entre -180° y 180° (son %1° y %2°).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Automatic weights</source>
        <translation>Pesos automáticos</translation>
    </message>
</context>
<context>
    <name>ViewportInput</name>
    <message>
        <source>%1 (%2, %3, %4)</source>
        <translation>%1 (%2, %3, %4)</translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <source>z %1, y %2</source>
        <translation>z %1, y %2</translation>
    </message>
    <message>
        <source>x %1, z %2</source>
        <translation>x %1, z %2</translation>
    </message>
</context>
<context>
    <name>ViewportWidget</name>
    <message>
        <source>Front</source>
        <translation>Frontal</translation>
    </message>
    <message>
        <source>Side (right)</source>
        <translation>Lateral (derecha)</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Perspective</source>
        <translation>Perspectiva</translation>
    </message>
</context>
<context>
    <name>WeightBrush</name>
    <message>
        <source>The brush radius must be a positive number.</source>
        <translation>El radio del pincel debe ser un número positivo.</translation>
    </message>
    <message>
        <source>The brush strength must be between 0 and 1.</source>
        <translation>La intensidad del pincel debe estar entre 0 y 1.</translation>
    </message>
    <message>
        <source>The brush weight must be between 0 and 1.</source>
        <translation>El peso del pincel debe estar entre 0 y 1.</translation>
    </message>
    <message>
        <source>The brush spacing must be between 0.01 and 10 times the radius.</source>
        <translation>El espaciado del pincel debe estar entre 0,01 y 10 veces el radio.</translation>
    </message>
    <message>
        <source>There is no mesh to paint.</source>
        <translation>No hay ninguna malla que pintar.</translation>
    </message>
    <message>
        <source>The joint to paint does not exist.</source>
        <translation>La articulación que pintar no existe.</translation>
    </message>
    <message>
        <source>Joint %1 is locked: unlock it to paint it.</source>
        <translation>La articulación %1 está bloqueada: desbloquéela para pintarla.</translation>
    </message>
    <message>
        <source>The brush needs one position per vertex (%1 for %2 vertices).</source>
        <translation>El pincel necesita una posición por vértice (%1 para %2 vértices).</translation>
    </message>
    <message>
        <source>Some vertex positions are not numbers.</source>
        <translation>Algunas posiciones de vértices no son números.</translation>
    </message>
    <message>
        <source>Painting front faces only needs the vertex normals.</source>
        <translation>Para pintar solo las caras frontales se necesitan las normales de los vértices.</translation>
    </message>
    <message>
        <source>The mirror joint %1 is locked: unlock it to paint with X-mirror.</source>
        <translation>La articulación simétrica %1 está bloqueada: desbloquéela para pintar con espejo en X.</translation>
    </message>
</context>
<context>
    <name>WeightTools</name>
    <message>
        <source>The joint to assign does not exist.</source>
        <translation>La articulación a la que asignar no existe.</translation>
    </message>
    <message>
        <source>The weight to assign must be above 0 and at most 100 %.</source>
        <translation>El peso que asignar debe ser mayor que 0 y como mucho del 100 %.</translation>
    </message>
    <message>
        <source>The joint to remove does not exist.</source>
        <translation>La articulación de la que quitar no existe.</translation>
    </message>
    <message>
        <source>The number of influences must be 1 to %1.</source>
        <translation>El número de influencias debe ser de 1 a %1.</translation>
    </message>
    <message>
        <source>The clean threshold must be from 0 to below 1.</source>
        <translation>El umbral de limpieza debe ser de 0 a menos de 1.</translation>
    </message>
    <message>
        <source>The mirror map was made for another mesh.</source>
        <translation>El mapa de simetría se hizo para otra malla.</translation>
    </message>
    <message>
        <source>The number of smoothing passes must be 1 to 1000.</source>
        <translation>El número de pasadas de suavizado debe ser de 1 a 1000.</translation>
    </message>
    <message>
        <source>The smoothing factor must be above 0 and at most 1.</source>
        <translation>El factor de suavizado debe ser mayor que 0 y como mucho 1.</translation>
    </message>
</context>
<context>
    <name>WeightsCommand</name>
    <message>
        <source>marionette-cli weights: automatic skin weights for the rig of a model. heat: bone heat (Baran &amp; Popović, as in Blender), diffused over the surface from the nearest bone each vertex sees; envelope: by distance to the bones. Every vertex gets 1 to 4 influences in whole percents summing to 100; a loose part that no bone reaches goes whole to its nearest bone and is listed. An .ms3d OUT keeps the weights.</source>
        <translation>marionette-cli weights: pesos de piel automáticos para el esqueleto de un modelo. heat: calor de huesos (Baran y Popović, como en Blender), difundido por la superficie desde el hueso más cercano que ve cada vértice; envelope: según la distancia a los huesos. Cada vértice recibe de 1 a 4 influencias en porcentajes enteros que suman 100; una parte suelta a la que no llega ningún hueso pasa entera a su hueso más cercano y se enumera. Un OUT .ms3d conserva los pesos.</translation>
    </message>
    <message>
        <source>Rigged model (%1).</source>
        <translation>Modelo con esqueleto (%1).</translation>
    </message>
    <message>
        <source>File to write (%1).</source>
        <translation>Archivo de salida (%1).</translation>
    </message>
    <message>
        <source>Method: heat or envelope.</source>
        <translation>Método: heat o envelope.</translation>
    </message>
    <message>
        <source>method</source>
        <translation>método</translation>
    </message>
    <message>
        <source>Weigh only these joints (names, comma-separated): what a vertex gives to the other joints stays, the rest is shared among these.</source>
        <translation>Calcula solo los pesos de estas articulaciones (nombres separados por comas): lo que un vértice da a las demás articulaciones se mantiene y el resto se reparte entre estas.</translation>
    </message>
    <message>
        <source>names</source>
        <translation>nombres</translation>
    </message>
    <message>
        <source>Weigh only the vertices the MS3D file marks selected; the others keep their weights.</source>
        <translation>Calcula solo los pesos de los vértices que el archivo MS3D marca como seleccionados; los demás conservan sus pesos.</translation>
    </message>
    <message>
        <source>marionette-cli weights IN OUT --auto heat|envelope [--joints A,B,…] [--selected]</source>
        <translation>marionette-cli weights IN OUT --auto heat|envelope [--joints A,B,…] [--selected]</translation>
    </message>
    <message>
        <source>--auto is required</source>
        <translation>--auto es obligatorio</translation>
    </message>
    <message>
        <source>unknown method &apos;%1&apos; (choose heat or envelope)</source>
        <translation>método desconocido &apos;%1&apos; (elija heat o envelope)</translation>
    </message>
    <message>
        <source>--joints needs joint names separated by commas</source>
        <translation>--joints necesita nombres de articulación separados por comas</translation>
    </message>
    <message>
        <source>the file has no rig (no joints) to weigh to</source>
        <translation>el archivo no tiene esqueleto (no hay articulaciones) al que asignar los pesos</translation>
    </message>
    <message>
        <source>unknown joint &apos;%1&apos;</source>
        <translation>articulación desconocida &apos;%1&apos;</translation>
    </message>
    <message>
        <source>no vertex is selected (--selected uses the MS3D selected flag)</source>
        <translation>no hay ningún vértice seleccionado (--selected usa el indicador de selección de MS3D)</translation>
    </message>
    <message numerus="yes">
        <source>island %1 (%n vertices) is reached by no bone: it follows &apos;%2&apos; whole</source>
        <translation>
            <numerusform>ningún hueso alcanza la isla %1 (%n vértice): sigue entera a &apos;%2&apos;</numerusform>
            <numerusform>ningún hueso alcanza la isla %1 (%n vértices): sigue entera a &apos;%2&apos;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n more islands are reached by no bone (see fallback_islands)</source>
        <translation>
            <numerusform>ningún hueso alcanza %n isla más (véase fallback_islands)</numerusform>
            <numerusform>ningún hueso alcanza %n islas más (véase fallback_islands)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>X3dFormat</name>
    <message>
        <source>X3D H-Anim humanoid</source>
        <translation>Humanoide H-Anim X3D</translation>
    </message>
    <message>
        <source>X3D files can be exported, not read</source>
        <translation>Los archivos X3D se pueden exportar, pero no leer</translation>
    </message>
    <message>
        <source>cannot write the file: %1</source>
        <translation>no se puede escribir el archivo: %1</translation>
    </message>
</context>
<context>
    <name>marionette::AnimationController</name>
    <message numerus="yes">
        <source>Set %n keys at frame %1</source>
        <translation>
            <numerusform>Insertar %n clave en el fotograma %1</numerusform>
            <numerusform>Insertar %n claves en el fotograma %1</numerusform>
        </translation>
    </message>
    <message>
        <source>No keys at frame %1.</source>
        <translation>No hay claves en el fotograma %1.</translation>
    </message>
    <message>
        <source>Delete keys at frame %1</source>
        <translation>Eliminar las claves del fotograma %1</translation>
    </message>
    <message>
        <source>Set the frame count to %1</source>
        <translation>Fijar el número de fotogramas en %1</translation>
    </message>
    <message>
        <source>Set the frame rate to %1 fps</source>
        <translation>Fijar la frecuencia de fotogramas en %1 fps</translation>
    </message>
    <message>
        <source>Store pose %1</source>
        <translation>Guardar la pose %1</translation>
    </message>
    <message>
        <source>Stored pose %1 at frame %2.</source>
        <translation>Pose %1 guardada en el fotograma %2.</translation>
    </message>
    <message>
        <source>There is no pose called %1.</source>
        <translation>No hay ninguna pose llamada %1.</translation>
    </message>
    <message>
        <source>Set keys first: there is nothing to play.</source>
        <translation>Inserte antes claves: no hay nada que reproducir.</translation>
    </message>
    <message>
        <source>Finish the current drag first.</source>
        <translation>Termine antes el arrastre actual.</translation>
    </message>
</context>
<context>
    <name>marionette::Autosave</name>
    <message>
        <source>Cannot create the recovery folder %1.</source>
        <translation>No se puede crear la carpeta de recuperación %1.</translation>
    </message>
    <message>
        <source>Cannot lock the recovery file %1.</source>
        <translation>No se puede bloquear el archivo de recuperación %1.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>marionette::BrushPanel</name>
    <message>
        <source>Radius</source>
        <translation>Radio</translation>
    </message>
    <message>
        <source>Strength</source>
        <translation>Intensidad</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Peso</translation>
    </message>
    <message>
        <source>Spacing</source>
        <translation>Espaciado</translation>
    </message>
    <message>
        <source>Falloff</source>
        <translation>Atenuación</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Brush radius on the screen (F in the views resizes it)</source>
        <translation>Radio del pincel en la pantalla (F en las vistas lo cambia de tamaño)</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>How much of the weight one dab applies at the brush centre</source>
        <translation>Cuánto del peso aplica un toque en el centro del pincel</translation>
    </message>
    <message>
        <source>The weight the brush paints towards (or adds, or subtracts)</source>
        <translation>El peso hacia el que pinta el pincel (o que suma o resta)</translation>
    </message>
    <message>
        <source> % of the radius</source>
        <translation> % del radio</translation>
    </message>
    <message>
        <source>Distance between dabs along a stroke</source>
        <translation>Distancia entre toques a lo largo de un trazo</translation>
    </message>
    <message>
        <source>Smooth</source>
        <translation>Suave</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Esférica</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Lineal</translation>
    </message>
    <message>
        <source>Sharp</source>
        <translation>Aguda</translation>
    </message>
    <message>
        <source>Constant</source>
        <translation>Constante</translation>
    </message>
    <message>
        <source>Mix</source>
        <translation>Mezclar</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Sumar</translation>
    </message>
    <message>
        <source>Subtract</source>
        <translation>Restar</translation>
    </message>
    <message>
        <source>Lighten</source>
        <translation>Aclarar</translation>
    </message>
    <message>
        <source>Darken</source>
        <translation>Oscurecer</translation>
    </message>
    <message>
        <source>Blur</source>
        <translation>Difuminar</translation>
    </message>
    <message>
        <source>Front faces only</source>
        <translation>Solo caras frontales</translation>
    </message>
    <message>
        <source>Accumulate</source>
        <translation>Acumular</translation>
    </message>
    <message>
        <source>Off: one coat per stroke, however often the brush passes. On: every dab adds up</source>
        <translation>Desactivado: una sola capa por trazo, por muchas veces que pase el pincel. Activado: cada toque se suma</translation>
    </message>
    <message>
        <source>Auto-normalise</source>
        <translation>Normalizar automáticamente</translation>
    </message>
    <message>
        <source>The other unlocked joints of a vertex share the rest of its weight in proportion</source>
        <translation>Las demás articulaciones desbloqueadas de un vértice se reparten proporcionalmente el resto de su peso</translation>
    </message>
    <message>
        <source>X-mirror</source>
        <translation>Espejo en X</translation>
    </message>
    <message>
        <source>Paint the l_/r_ partner joint on the mirrored vertices too</source>
        <translation>Pintar también la articulación pareja l_/r_ en los vértices reflejados</translation>
    </message>
</context>
<context>
    <name>marionette::DhPanel</name>
    <message>
        <source>Select the chain&apos;s end joint (and its first joint) first.</source>
        <translation>Seleccione antes la articulación final de la cadena (y su primera articulación).</translation>
    </message>
    <message>
        <source>No chain: select a chain&apos;s joints and use Pose ▸ DH Chain from Selection.</source>
        <translation>No hay cadena: seleccione las articulaciones de una cadena y use Pose ▸ Cadena DH a partir de la selección.</translation>
    </message>
    <message numerus="yes">
        <source>Chain %1 → %2: %n links</source>
        <translation>
            <numerusform>Cadena %1 → %2: %n eslabón</numerusform>
            <numerusform>Cadena %1 → %2: %n eslabones</numerusform>
        </translation>
    </message>
    <message>
        <source>fixed</source>
        <translation>fija</translation>
    </message>
    <message>
        <source>T = A1…An:
%1
FK of %2 in the frame of %3&apos;s parent (largest difference %4):
%5</source>
        <translation>T = A1…An:
%1
Cinemática directa de %2 en el sistema de referencia del padre de %3 (diferencia máxima %4):
%5</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Eje</translation>
    </message>
    <message>
        <source>θ (°)</source>
        <translation>θ (°)</translation>
    </message>
    <message>
        <source>d</source>
        <translation>d</translation>
    </message>
    <message>
        <source>a</source>
        <translation>a</translation>
    </message>
    <message>
        <source>α (°)</source>
        <translation>α (°)</translation>
    </message>
    <message>
        <source>q (°)</source>
        <translation>q (°)</translation>
    </message>
    <message>
        <source>T = A1…An of the edited chain (from the frame of %1&apos;s parent; the skeleton is unchanged):
%2</source>
        <translation>T = A1…An de la cadena editada (desde el sistema de referencia del padre de %1; el esqueleto no cambia):
%2</translation>
    </message>
    <message>
        <source>link %1</source>
        <translation>eslabón %1</translation>
    </message>
    <message>
        <source>“%1” is not a number: link %2 keeps its value.</source>
        <translation>«%1» no es un número: el eslabón %2 conserva su valor.</translation>
    </message>
    <message>
        <source>Edit as a robot chain</source>
        <translation>Editar como cadena de robot</translation>
    </message>
    <message>
        <source>Edit θ, d, a, α and q yourself, add and remove links: T and the frames follow the table; the skeleton is not changed</source>
        <translation>Edite θ, d, a, α y q usted mismo, añada y quite eslabones: T y los sistemas de referencia siguen la tabla; el esqueleto no cambia</translation>
    </message>
    <message>
        <source>Add Link</source>
        <translation>Añadir eslabón</translation>
    </message>
    <message>
        <source>Remove Link</source>
        <translation>Quitar eslabón</translation>
    </message>
</context>
<context>
    <name>marionette::DofLimitsEditor</name>
    <message>
        <source>Minimum</source>
        <translation>Mínimo</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Máximo</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Ángulo</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>Libre</translation>
    </message>
    <message>
        <source>No limit on this axis</source>
        <translation>Sin límite en este eje</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Euler box (X, Y, Z ranges)</source>
        <translation>Caja de Euler (rangos en X, Y, Z)</translation>
    </message>
    <message>
        <source>Swing-twist (cone and twist)</source>
        <translation>Swing-twist (cono y torsión)</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Bloquear</translation>
    </message>
    <message>
        <source>The axis does not move (it holds 0°, or the bound nearest 0°)</source>
        <translation>El eje no se mueve (se queda en 0° o en el límite más cercano a 0°)</translation>
    </message>
    <message>
        <source>Presets</source>
        <translation>Preajustes</translation>
    </message>
    <message>
        <source>Limits from the paper&apos;s table or the H-Anim range-of-motion data</source>
        <translation>Límites de la tabla del artículo o de los datos de rango de movimiento de H-Anim</translation>
    </message>
    <message>
        <source>Paper&apos;s Table: This Joint</source>
        <translation>Tabla del artículo: esta articulación</translation>
    </message>
    <message>
        <source>Paper&apos;s Table: All Joints</source>
        <translation>Tabla del artículo: todas las articulaciones</translation>
    </message>
    <message>
        <source>H-Anim ROM Defaults: This Joint</source>
        <translation>Rango de movimiento H-Anim por defecto: esta articulación</translation>
    </message>
    <message>
        <source>H-Anim ROM Defaults: All Joints</source>
        <translation>Rango de movimiento H-Anim por defecto: todas las articulaciones</translation>
    </message>
    <message>
        <source>Mirror to Other Side</source>
        <translation>Reflejar en el otro lado</translation>
    </message>
    <message>
        <source>Give the l_/r_ partner these limits, mirrored across X</source>
        <translation>Dar estos límites a la pareja l_/r_, reflejados respecto a X</translation>
    </message>
</context>
<context>
    <name>marionette::FaceTool</name>
    <message>
        <source>Face</source>
        <translation>Cara</translation>
    </message>
    <message>
        <source>Face: click the second vertex (Esc starts over)</source>
        <translation>Cara: haga clic en el segundo vértice (Esc vuelve a empezar)</translation>
    </message>
    <message>
        <source>Face: click the third vertex (Esc starts over)</source>
        <translation>Cara: haga clic en el tercer vértice (Esc vuelve a empezar)</translation>
    </message>
    <message>
        <source>Face: click three vertices to make a triangle facing the view</source>
        <translation>Cara: haga clic en tres vértices para crear un triángulo orientado hacia la vista</translation>
    </message>
    <message>
        <source>No vertex there: click closer to a vertex</source>
        <translation>No hay ningún vértice ahí: haga clic más cerca de un vértice</translation>
    </message>
    <message>
        <source>That vertex is already a corner of this face: a face needs three distinct vertices</source>
        <translation>Ese vértice ya es una esquina de esta cara: una cara necesita tres vértices distintos</translation>
    </message>
</context>
<context>
    <name>marionette::FileController</name>
    <message>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The project %1 has unsaved changes. Save them first?</source>
        <translation>El proyecto %1 tiene cambios sin guardar. ¿Guardarlos antes?</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <source>Discard Changes</source>
        <translation>Descartar los cambios</translation>
    </message>
    <message>
        <source>New project</source>
        <translation>Proyecto nuevo</translation>
    </message>
    <message>
        <source>Reading %1 cancelled</source>
        <translation>Lectura de %1 cancelada</translation>
    </message>
    <message>
        <source>Cannot Read File</source>
        <translation>No se puede leer el archivo</translation>
    </message>
    <message>
        <source>Marionette cannot read %1.

%2</source>
        <translation>Marionette no puede leer %1.

%2</translation>
    </message>
    <message>
        <source>Read with Warnings</source>
        <translation>Leído con advertencias</translation>
    </message>
    <message>
        <source>%1 was read, but:

%2</source>
        <translation>Se ha leído %1, pero:

%2</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Abriendo %1…</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Abierto %1</translation>
    </message>
    <message>
        <source>%1 no longer exists; it was removed from the recent files.</source>
        <translation>%1 ya no existe; se ha quitado de los archivos recientes.</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>Importando %1…</translation>
    </message>
    <message>
        <source>Cannot Import Mesh</source>
        <translation>No se puede importar la malla</translation>
    </message>
    <message>
        <source>The mesh in %1 cannot be imported.

%2</source>
        <translation>La malla de %1 no se puede importar.

%2</translation>
    </message>
    <message>
        <source>It is empty.</source>
        <translation>Está vacía.</translation>
    </message>
    <message>
        <source>Imported %1</source>
        <translation>Importado %1</translation>
    </message>
    <message>
        <source>Cannot Import Image</source>
        <translation>No se puede importar la imagen</translation>
    </message>
    <message>
        <source>%1 is not an image Marionette can read (PNG, JPEG or BMP).</source>
        <translation>%1 no es una imagen que Marionette pueda leer (PNG, JPEG o BMP).</translation>
    </message>
    <message>
        <source>%1 cannot be added as a sketch.

%2</source>
        <translation>%1 no se puede añadir como boceto.

%2</translation>
    </message>
    <message>
        <source>Added sketch %1</source>
        <translation>Boceto %1 añadido</translation>
    </message>
    <message>
        <source>Reference Image</source>
        <translation>Imagen de referencia</translation>
    </message>
    <message>
        <source>Which view should %1 stand behind?</source>
        <translation>¿Detrás de qué vista debe colocarse %1?</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Frontal</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lateral</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Cannot Import File</source>
        <translation>No se puede importar el archivo</translation>
    </message>
    <message>
        <source>%1 is neither a mesh nor an image Marionette can read.</source>
        <translation>%1 no es ni una malla ni una imagen que Marionette pueda leer.</translation>
    </message>
    <message>
        <source>Cannot Save Project</source>
        <translation>No se puede guardar el proyecto</translation>
    </message>
    <message>
        <source>The project was not saved to %1.

%2</source>
        <translation>El proyecto no se ha guardado en %1.

%2</translation>
    </message>
    <message>
        <source>Saved with Warnings</source>
        <translation>Guardado con advertencias</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation>No se puede exportar</translation>
    </message>
    <message>
        <source>Nothing was written to %1.

%2</source>
        <translation>No se ha escrito nada en %1.

%2</translation>
    </message>
    <message>
        <source>Exported with Warnings</source>
        <translation>Exportado con advertencias</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <source>Open Project or Mesh</source>
        <translation>Abrir proyecto o malla</translation>
    </message>
    <message>
        <source>Import Mesh</source>
        <translation>Importar malla</translation>
    </message>
    <message>
        <source>Import Reference Image</source>
        <translation>Importar imagen de referencia</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Guardar el proyecto como</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>sin-titulo</translation>
    </message>
    <message>
        <source>This build of Marionette cannot write %1 files.</source>
        <translation>Esta compilación de Marionette no puede escribir archivos %1.</translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation>Exportar %1</translation>
    </message>
    <message>
        <source>-posed</source>
        <translation>-en-pose</translation>
    </message>
    <message>
        <source>-compatible</source>
        <translation>-compatible</translation>
    </message>
    <message>
        <source>an untitled project</source>
        <translation>un proyecto sin título</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>Recuperar el trabajo sin guardar</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Recuperar</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Descartar</translation>
    </message>
    <message>
        <source>Recovering…</source>
        <translation>Recuperando…</translation>
    </message>
    <message>
        <source>Recovered %1</source>
        <translation>Recuperado %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Projects are saved as MilkShape 3D (.ms3d) or glTF (.glb, .gltf) files; %1 is neither. Use File ▸ Export to write other formats.</source>
        <translation>Los proyectos se guardan como archivos MilkShape 3D (.ms3d) o glTF (.glb, .gltf); %1 no es ninguno de ellos. Use Archivo ▸ Exportar para escribir otros formatos.</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more.</source>
        <translation>
            <numerusform>… y %n más.</numerusform>
            <numerusform>… y %n más.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 cannot hold everything this project has:
%2

</source>
        <translation>%1 no puede contener todo lo que tiene este proyecto:
%2

</translation>
    </message>
    <message>
        <source>Marionette can make it fit (shorten and transliterate the names, round the weights: one undo step) and save, or save everything as glTF (%1) instead. Cancel to rename things yourself.</source>
        <translation>Marionette puede adaptarlo (acortando y transliterando los nombres y redondeando los pesos, en un solo paso de deshacer) y guardarlo, o bien guardarlo todo como glTF (%1). Cancele para cambiar los nombres usted mismo.</translation>
    </message>
    <message>
        <source>Make It Fit and Save</source>
        <translation>Adaptar y guardar</translation>
    </message>
    <message>
        <source>Only another format can hold it: save it as glTF (%1), which keeps everything.</source>
        <translation>Solo otro formato puede contenerlo: guárdelo como glTF (%1), que lo conserva todo.</translation>
    </message>
    <message>
        <source>Save as glTF</source>
        <translation>Guardar como glTF</translation>
    </message>
    <message>
        <source>MS3D Cannot Hold This Project</source>
        <translation>MS3D no puede contener este proyecto</translation>
    </message>
    <message>
        <source>Project Changed to Fit MS3D</source>
        <translation>Proyecto adaptado a MS3D</translation>
    </message>
    <message>
        <source>These changes were made (Undo takes them back):
%1</source>
        <translation>Se han hecho estos cambios (Deshacer los revierte):
%1</translation>
    </message>
    <message>
        <source>Marionette did not close properly. Recover the changes to %1 autosaved on %2?</source>
        <translation>Marionette no se cerró correctamente. ¿Recuperar los cambios en %1 guardados automáticamente el %2?</translation>
    </message>
    <message>
        <source>(Autosaved session %1 of %2.)</source>
        <translation>(Sesión autoguardada %1 de %2.)</translation>
    </message>
    <message>
        <source>Keep for Later</source>
        <translation>Conservar para más tarde</translation>
    </message>
    <message>
        <source>Cannot Recover</source>
        <translation>No se puede recuperar</translation>
    </message>
    <message>
        <source>The autosaved copy %1 could not be read; it was kept.</source>
        <translation>No se ha podido leer la copia autoguardada %1; se ha conservado.</translation>
    </message>
    <message numerus="yes">
        <source>Recovered %1; %n other autosaved sessions are kept for the next start.</source>
        <translation>
            <numerusform>Recuperado %1; se conserva %n sesión autoguardada más para el próximo inicio.</numerusform>
            <numerusform>Recuperado %1; se conservan %n sesiones autoguardadas más para el próximo inicio.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>marionette::GroupsPanel</name>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source>The group is hidden: tick Visible to select its faces.</source>
        <translation>El grupo está oculto: marque Visible para seleccionar sus caras.</translation>
    </message>
    <message>
        <source>Select the faces of the new group first (Ctrl+3).</source>
        <translation>Seleccione antes las caras del nuevo grupo (Ctrl+3).</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Grupo</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>Triángulos</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Material</translation>
    </message>
    <message>
        <source>Visible</source>
        <translation>Visible</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Comment</source>
        <translation>Comentario</translation>
    </message>
    <message>
        <source>At most 31 Latin-1 characters (what MS3D stores)</source>
        <translation>Como mucho 31 caracteres Latin-1 (lo que guarda MS3D)</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Seleccionar</translation>
    </message>
    <message>
        <source>Select the group&apos;s faces</source>
        <translation>Seleccionar las caras del grupo</translation>
    </message>
    <message>
        <source>Regroup</source>
        <translation>Reagrupar</translation>
    </message>
    <message>
        <source>Make a new group of the selected faces</source>
        <translation>Crear un grupo nuevo con las caras seleccionadas</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Dividir</translation>
    </message>
    <message>
        <source>Split the group into its connected parts</source>
        <translation>Dividir el grupo en sus partes conectadas</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplicar</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Delete the group with its faces</source>
        <translation>Eliminar el grupo con sus caras</translation>
    </message>
</context>
<context>
    <name>marionette::JointInspector</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>H-Anim name</source>
        <translation>Nombre H-Anim</translation>
    </message>
    <message>
        <source>Parent</source>
        <translation>Padre</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Desplazamiento</translation>
    </message>
    <message>
        <source>Rest rotation</source>
        <translation>Rotación de reposo</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Hinge axis</source>
        <translation>Eje de la bisagra</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Límites</translation>
    </message>
    <message>
        <source>Ball (3 angles)</source>
        <translation>Rótula (3 ángulos)</translation>
    </message>
    <message>
        <source>Hinge (1 angle)</source>
        <translation>Bisagra (1 ángulo)</translation>
    </message>
    <message>
        <source>Fixed</source>
        <translation>Fija</translation>
    </message>
    <message>
        <source>Select a joint in a view or in the outliner to edit it.</source>
        <translation>Seleccione una articulación en una vista o en el árbol del esqueleto para editarla.</translation>
    </message>
    <message>
        <source>Pivot relative to the parent joint, in the parent&apos;s frame (X, Y, Z)</source>
        <translation>Pivote relativo a la articulación padre, en el sistema de referencia del padre (X, Y, Z)</translation>
    </message>
    <message>
        <source>Rest rotation in degrees about X, then Y, then Z</source>
        <translation>Rotación de reposo en grados alrededor de X, luego Y, luego Z</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>(none: a root)</source>
        <translation>(ninguno: una raíz)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>The preset has no limits for %1.</source>
        <translation>El preajuste no tiene límites para %1.</translation>
    </message>
    <message>
        <source>Apply the paper&apos;s limits</source>
        <translation>Aplicar los límites del artículo</translation>
    </message>
    <message>
        <source>Apply H-Anim ROM limits</source>
        <translation>Aplicar los límites de rango de movimiento H-Anim</translation>
    </message>
    <message>
        <source>This joint has no l_/r_ partner.</source>
        <translation>Esta articulación no tiene pareja l_/r_.</translation>
    </message>
    <message>
        <source>Mirror limits</source>
        <translation>Reflejar los límites</translation>
    </message>
</context>
<context>
    <name>marionette::LimitsTool</name>
    <message>
        <source>Edit limits</source>
        <translation>Editar límites</translation>
    </message>
    <message>
        <source>Drag a handle of the limit gizmo to move that limit (Ctrl: 5° steps); the joint shows the pose at the limit while you drag; Esc cancels</source>
        <translation>Arrastre un tirador del gizmo de límites para mover ese límite (Ctrl: pasos de 5°); mientras arrastra, la articulación muestra la pose en el límite; Esc cancela</translation>
    </message>
    <message>
        <source>%1: minimum %2°</source>
        <translation>%1: mínimo %2°</translation>
    </message>
    <message>
        <source>%1: %2 minimum %3°</source>
        <translation>%1: mínimo de %2 %3°</translation>
    </message>
    <message>
        <source>%1: maximum %2°</source>
        <translation>%1: máximo %2°</translation>
    </message>
    <message>
        <source>%1: %2 maximum %3°</source>
        <translation>%1: máximo de %2 %3°</translation>
    </message>
    <message>
        <source>%1: twist minimum %2°</source>
        <translation>%1: mínimo de torsión %2°</translation>
    </message>
    <message>
        <source>%1: twist maximum %2°</source>
        <translation>%1: máximo de torsión %2°</translation>
    </message>
    <message>
        <source>%1: swing towards %2 %3°</source>
        <translation>%1: balanceo hacia %2 %3°</translation>
    </message>
</context>
<context>
    <name>marionette::MainActions</name>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nuevo</translation>
    </message>
    <message>
        <source>Start an empty project</source>
        <translation>Empezar un proyecto vacío</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>Open a project or a mesh</source>
        <translation>Abrir un proyecto o una malla</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Save the project as MilkShape 3D (.ms3d)</source>
        <translation>Guardar el proyecto como MilkShape 3D (.ms3d)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Import Mesh…</source>
        <translation>&amp;Importar malla…</translation>
    </message>
    <message>
        <source>Replace the mesh with one from an OBJ, OFF, PLY, STL or MS3D file</source>
        <translation>Reemplazar la malla por la de un archivo OBJ, OFF, PLY, STL o MS3D</translation>
    </message>
    <message>
        <source>Import &amp;Reference Image…</source>
        <translation>Importar imagen de &amp;referencia…</translation>
    </message>
    <message>
        <source>Put a sketch behind the model in the front, side or top view</source>
        <translation>Poner un boceto detrás del modelo en la vista frontal, lateral o superior</translation>
    </message>
    <message>
        <source>&amp;MilkShape 3D (compatible)…</source>
        <translation>&amp;MilkShape 3D (compatible)…</translation>
    </message>
    <message>
        <source>Write an .ms3d file every MilkShape 3D reader accepts</source>
        <translation>Escribir un archivo .ms3d que acepte cualquier lector de MilkShape 3D</translation>
    </message>
    <message>
        <source>Wavefront &amp;OBJ…</source>
        <translation>Wavefront &amp;OBJ…</translation>
    </message>
    <message>
        <source>Stanford &amp;PLY…</source>
        <translation>Stanford &amp;PLY…</translation>
    </message>
    <message>
        <source>OBJ in the Current &amp;Pose…</source>
        <translation>OBJ en la &amp;pose actual…</translation>
    </message>
    <message>
        <source>PLY in the Current P&amp;ose…</source>
        <translation>PLY en la p&amp;ose actual…</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>&amp;Vaciar la lista</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;Delete Joint</source>
        <translation>&amp;Eliminar articulación</translation>
    </message>
    <message>
        <source>Remove the selected joints; their children move to the parent</source>
        <translation>Eliminar las articulaciones seleccionadas; sus hijas pasan al padre</translation>
    </message>
    <message>
        <source>Re&amp;name Joint</source>
        <translation>Re&amp;nombrar articulación</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferencias…</translation>
    </message>
    <message>
        <source>&amp;Quad View</source>
        <translation>&amp;Cuatro vistas</translation>
    </message>
    <message>
        <source>&amp;Front View</source>
        <translation>Vista &amp;frontal</translation>
    </message>
    <message>
        <source>&amp;Side View</source>
        <translation>Vista &amp;lateral</translation>
    </message>
    <message>
        <source>&amp;Top View</source>
        <translation>Vista &amp;superior</translation>
    </message>
    <message>
        <source>&amp;Perspective View</source>
        <translation>Vista en &amp;perspectiva</translation>
    </message>
    <message>
        <source>&amp;Maximise View Under Cursor</source>
        <translation>&amp;Maximizar la vista bajo el cursor</translation>
    </message>
    <message>
        <source>Frame &amp;All</source>
        <translation>Encuadrar &amp;todo</translation>
    </message>
    <message>
        <source>Frame Se&amp;lected</source>
        <translation>Encuadrar la se&amp;lección</translation>
    </message>
    <message>
        <source>Show &amp;Grid</source>
        <translation>Mostrar la &amp;cuadrícula</translation>
    </message>
    <message>
        <source>Show &amp;Bones</source>
        <translation>Mostrar los &amp;huesos</translation>
    </message>
    <message>
        <source>&amp;Solid</source>
        <translation>&amp;Sólido</translation>
    </message>
    <message>
        <source>&amp;Wireframe</source>
        <translation>&amp;Alambre</translation>
    </message>
    <message>
        <source>Solid + W&amp;ireframe</source>
        <translation>Sólido + a&amp;lambre</translation>
    </message>
    <message>
        <source>&amp;X-Ray</source>
        <translation>&amp;Rayos X</translation>
    </message>
    <message>
        <source>LOA &amp;1</source>
        <translation>LOA &amp;1</translation>
    </message>
    <message>
        <source>LOA &amp;2</source>
        <translation>LOA &amp;2</translation>
    </message>
    <message>
        <source>LOA &amp;3</source>
        <translation>LOA &amp;3</translation>
    </message>
    <message>
        <source>&amp;Paper (14 joints)</source>
        <translation>&amp;Artículo (14 articulaciones)</translation>
    </message>
    <message>
        <source>&amp;Place at Origin (H-Anim)</source>
        <translation>&amp;Colocar en el origen (H-Anim)</translation>
    </message>
    <message>
        <source>Scale and move the model and skeleton into the H-Anim frame, fitting the skeleton to the mesh</source>
        <translation>Escalar y mover el modelo y el esqueleto al sistema de referencia H-Anim, ajustando el esqueleto a la malla</translation>
    </message>
    <message>
        <source>Add &amp;Child Joint</source>
        <translation>Añadir articulación &amp;hija</translation>
    </message>
    <message>
        <source>&amp;Mirror Mode</source>
        <translation>Modo &amp;espejo</translation>
    </message>
    <message>
        <source>Edits of l_ joints also change their r_ partners, mirrored across X</source>
        <translation>Las ediciones de las articulaciones l_ cambian también sus pares r_, reflejadas respecto a X</translation>
    </message>
    <message>
        <source>&amp;About Marionette</source>
        <translation>&amp;Acerca de Marionette</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>Atajos de &amp;teclado</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>E&amp;xportar</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>S&amp;hading</source>
        <translation>S&amp;ombreado</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <source>&amp;Skeleton</source>
        <translation>E&amp;squeleto</translation>
    </message>
    <message>
        <source>&amp;Insert H-Anim Template</source>
        <translation>&amp;Insertar plantilla H-Anim</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Herramientas</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Barra de herramientas principal</translation>
    </message>
    <message>
        <source>Insert H-Anim Template</source>
        <translation>Insertar plantilla H-Anim</translation>
    </message>
    <message>
        <source>Bones in &amp;Front</source>
        <translation>Huesos &amp;delante</translation>
    </message>
    <message>
        <source>Draw the skeleton over the mesh in every shading mode</source>
        <translation>Dibujar el esqueleto sobre la malla en todos los modos de sombreado</translation>
    </message>
    <message>
        <source>glTF &amp;Binary (.glb)…</source>
        <translation>glTF &amp;binario (.glb)…</translation>
    </message>
    <message>
        <source>The whole rig for game engines, three.js and Blender: mesh, skeleton, weights, materials, keys</source>
        <translation>El rig completo para motores de juego, three.js y Blender: malla, esqueleto, pesos, materiales, claves</translation>
    </message>
    <message>
        <source>glTF (.gltf + .&amp;bin)…</source>
        <translation>glTF (.gltf + .b&amp;in)…</translation>
    </message>
    <message>
        <source>X3D H-Anim &amp;Humanoid…</source>
        <translation>&amp;Humanoide X3D H-Anim…</translation>
    </message>
    <message>
        <source>An X3D 4.0 H-Anim humanoid with its joint limits and skin</source>
        <translation>Un humanoide H-Anim X3D 4.0 con los límites de sus articulaciones y su piel</translation>
    </message>
    <message>
        <source>&amp;BVH Motion…</source>
        <translation>Movimiento B&amp;VH…</translation>
    </message>
    <message>
        <source>The skeleton and its keyframes as BVH motion</source>
        <translation>El esqueleto y sus fotogramas clave como movimiento BVH</translation>
    </message>
    <message>
        <source>Select &amp;Joints</source>
        <translation>Seleccionar &amp;articulaciones</translation>
    </message>
    <message>
        <source>Clicks and boxes select joints</source>
        <translation>Los clics y los recuadros seleccionan articulaciones</translation>
    </message>
    <message>
        <source>Select &amp;Vertices</source>
        <translation>Seleccionar &amp;vértices</translation>
    </message>
    <message>
        <source>Clicks and boxes select mesh vertices</source>
        <translation>Los clics y los recuadros seleccionan vértices de la malla</translation>
    </message>
    <message>
        <source>Select &amp;Faces</source>
        <translation>Seleccionar &amp;caras</translation>
    </message>
    <message>
        <source>Clicks and boxes select mesh faces</source>
        <translation>Los clics y los recuadros seleccionan caras de la malla</translation>
    </message>
    <message>
        <source>Select &amp;All</source>
        <translation>Seleccionar &amp;todo</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>&amp;Deseleccionar todo</translation>
    </message>
    <message>
        <source>&amp;Invert Selection</source>
        <translation>&amp;Invertir la selección</translation>
    </message>
    <message>
        <source>&amp;Grow Selection</source>
        <translation>A&amp;mpliar la selección</translation>
    </message>
    <message>
        <source>&amp;Shrink Selection</source>
        <translation>&amp;Reducir la selección</translation>
    </message>
    <message>
        <source>Select &amp;Linked</source>
        <translation>Seleccionar c&amp;onectados</translation>
    </message>
    <message>
        <source>Extend the selection to the whole connected parts</source>
        <translation>Extender la selección a las partes conectadas completas</translation>
    </message>
    <message>
        <source>Select Vertices of &amp;Active Joint</source>
        <translation>Seleccionar vértices de la artic&amp;ulación activa</translation>
    </message>
    <message>
        <source>Select the vertices the active joint influences above the threshold of the Weights panel</source>
        <translation>Seleccionar los vértices en los que la articulación activa influye por encima del umbral del panel Pesos</translation>
    </message>
    <message>
        <source>&amp;No Weights</source>
        <translation>&amp;Sin pesos</translation>
    </message>
    <message>
        <source>Weights of the &amp;Current Joint</source>
        <translation>Pesos de la articulación &amp;actual</translation>
    </message>
    <message>
        <source>Colour the mesh by the current joint&apos;s weights: blue 0 %, red 100 %, magenta unweighted</source>
        <translation>Colorear la malla según los pesos de la articulación actual: azul 0 %, rojo 100 %, magenta sin pesos</translation>
    </message>
    <message>
        <source>&amp;Influence Count</source>
        <translation>Número de &amp;influencias</translation>
    </message>
    <message>
        <source>Colour each vertex by how many joints move it: blue 1, green 2, yellow 3, red 4, magenta none</source>
        <translation>Colorear cada vértice según cuántas articulaciones lo mueven: azul 1, verde 2, amarillo 3, rojo 4, magenta ninguna</translation>
    </message>
    <message>
        <source>&amp;Lasso</source>
        <translation>&amp;Lazo</translation>
    </message>
    <message>
        <source>Drag a free-hand outline instead of a box to select</source>
        <translation>Arrastrar un contorno a mano alzada en lugar de un recuadro para seleccionar</translation>
    </message>
    <message>
        <source>Ignore &amp;Back Faces</source>
        <translation>I&amp;gnorar caras traseras</translation>
    </message>
    <message>
        <source>Boxes and clicks skip vertices and faces that face away from the camera</source>
        <translation>Los recuadros y los clics omiten los vértices y las caras que no miran hacia la cámara</translation>
    </message>
    <message>
        <source>Se&amp;lect</source>
        <translation>Se&amp;lección</translation>
    </message>
    <message>
        <source>&amp;Weights</source>
        <translation>P&amp;esos</translation>
    </message>
    <message>
        <source>&amp;Textured</source>
        <translation>&amp;Texturizado</translation>
    </message>
    <message>
        <source>Draw the mesh with its materials&apos; colours and textures</source>
        <translation>Dibujar la malla con los colores y las texturas de sus materiales</translation>
    </message>
    <message>
        <source>Across &amp;X</source>
        <translation>Respecto a &amp;X</translation>
    </message>
    <message>
        <source>Across &amp;Y</source>
        <translation>Respecto a &amp;Y</translation>
    </message>
    <message>
        <source>Across &amp;Z</source>
        <translation>Respecto a &amp;Z</translation>
    </message>
    <message>
        <source>Along &amp;X</source>
        <translation>A lo largo de &amp;X</translation>
    </message>
    <message>
        <source>Along &amp;Y</source>
        <translation>A lo largo de &amp;Y</translation>
    </message>
    <message>
        <source>Along &amp;Z</source>
        <translation>A lo largo de &amp;Z</translation>
    </message>
    <message>
        <source>&amp;Align to Sketch Plane</source>
        <translation>&amp;Alinear con el plano del boceto</translation>
    </message>
    <message>
        <source>Put the selection into the plane of the front, side or top view under the cursor, through the 3D cursor</source>
        <translation>Llevar la selección al plano de la vista frontal, lateral o superior bajo el cursor, pasando por el cursor 3D</translation>
    </message>
    <message>
        <source>Add &amp;Primitive…</source>
        <translation>Añadir &amp;primitiva…</translation>
    </message>
    <message>
        <source>Add a sphere, geosphere, box, cylinder or plane</source>
        <translation>Añadir una esfera, geoesfera, caja, cilindro o plano</translation>
    </message>
    <message>
        <source>&amp;Cursor to Selection</source>
        <translation>&amp;Cursor a la selección</translation>
    </message>
    <message>
        <source>&amp;Extrude</source>
        <translation>&amp;Extruir</translation>
    </message>
    <message>
        <source>Pull the selected faces out by the distance of the Transform panel, with walls along their border</source>
        <translation>Extruir las caras seleccionadas la distancia indicada en el panel Transformar, con paredes a lo largo de su borde</translation>
    </message>
    <message>
        <source>&amp;Duplicate</source>
        <translation>&amp;Duplicar</translation>
    </message>
    <message>
        <source>De&amp;lete Selection</source>
        <translation>E&amp;liminar la selección</translation>
    </message>
    <message>
        <source>Delete the selected vertices or faces</source>
        <translation>Eliminar los vértices o las caras seleccionados</translation>
    </message>
    <message>
        <source>&amp;Weld Together</source>
        <translation>&amp;Soldar</translation>
    </message>
    <message>
        <source>S&amp;nap Together</source>
        <translation>&amp;Juntar</translation>
    </message>
    <message>
        <source>&amp;Unweld</source>
        <translation>Sepa&amp;rar</translation>
    </message>
    <message>
        <source>&amp;Reverse Winding</source>
        <translation>&amp;Invertir el sentido</translation>
    </message>
    <message>
        <source>&amp;Turn Edge</source>
        <translation>&amp;Girar arista</translation>
    </message>
    <message>
        <source>Turn the edge shared by the two selected faces</source>
        <translation>Girar la arista que comparten las dos caras seleccionadas</translation>
    </message>
    <message>
        <source>Subdivide in &amp;4</source>
        <translation>Subdividir en &amp;4</translation>
    </message>
    <message>
        <source>Subdivide in &amp;3</source>
        <translation>Subdividir en &amp;3</translation>
    </message>
    <message>
        <source>Smooth &amp;All Normals</source>
        <translation>Suavizar &amp;todas las normales</translation>
    </message>
    <message>
        <source>&amp;Flat (0)</source>
        <translation>&amp;Plano (0)</translation>
    </message>
    <message>
        <source>Group &amp;%1</source>
        <translation>Grupo &amp;%1</translation>
    </message>
    <message>
        <source>From &amp;Front</source>
        <translation>Desde la vista &amp;frontal</translation>
    </message>
    <message>
        <source>From &amp;Side</source>
        <translation>Desde la vista &amp;lateral</translation>
    </message>
    <message>
        <source>From &amp;Top</source>
        <translation>Desde la vista &amp;superior</translation>
    </message>
    <message>
        <source>&amp;Mesh</source>
        <translation>&amp;Malla</translation>
    </message>
    <message>
        <source>&amp;Mirror</source>
        <translation>Re&amp;flejar</translation>
    </message>
    <message>
        <source>&amp;Flatten</source>
        <translation>Apla&amp;nar</translation>
    </message>
    <message>
        <source>Smoothing &amp;Group</source>
        <translation>Grupo de s&amp;uavizado</translation>
    </message>
    <message>
        <source>&amp;Project UVs from View</source>
        <translation>Pr&amp;oyectar UV desde la vista</translation>
    </message>
</context>
<context>
    <name>marionette::MainWindow</name>
    <message>
        <source>Edit Refused</source>
        <translation>Edición rechazada</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Falló el autoguardado: %1</translation>
    </message>
    <message>
        <source>Autosave is off: %1</source>
        <translation>El autoguardado está desactivado: %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Deshacer %1</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rehacer %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>Skeleton</source>
        <translation>Esqueleto</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <source>Reference Images</source>
        <translation>Imágenes de referencia</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;abierto&gt;</translation>
    </message>
    <message>
        <source>About Marionette</source>
        <translation>Acerca de Marionette</translation>
    </message>
    <message>
        <source>Marionette %1

Modelling and rigging editor for H-Anim humanoid virtual agents: reference sketches, meshes, H-Anim skeletons, joint limits, MilkShape 3D projects.</source>
        <translation>Marionette %1

Editor de modelado y rigging de agentes virtuales humanoides H-Anim: bocetos de referencia, mallas, esqueletos H-Anim, límites de las articulaciones, proyectos de MilkShape 3D.</translation>
    </message>
    <message>
        <source>Frame the model in the view under the cursor</source>
        <translation>Encuadrar el modelo en la vista bajo el cursor</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>Frame the selection in the view under the cursor</source>
        <translation>Encuadrar la selección en la vista bajo el cursor</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <source>Mouse wheel</source>
        <translation>Rueda del ratón</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Desplazar</translation>
    </message>
    <message>
        <source>Middle or right drag; Alt+left drag in front, side and top</source>
        <translation>Arrastre central o derecho; Alt+arrastre izquierdo en las vistas frontal, lateral y superior</translation>
    </message>
    <message>
        <source>Orbit (perspective view)</source>
        <translation>Orbitar (vista en perspectiva)</translation>
    </message>
    <message>
        <source>Left drag or Alt+left drag</source>
        <translation>Arrastre izquierdo o Alt+arrastre izquierdo</translation>
    </message>
    <message>
        <source>Add to or remove from the selection</source>
        <translation>Añadir a la selección o quitar de ella</translation>
    </message>
    <message>
        <source>Ctrl+click</source>
        <translation>Ctrl+clic</translation>
    </message>
    <message>
        <source>Move a joint without its children (Move tool)</source>
        <translation>Mover una articulación sin sus hijas (herramienta Mover)</translation>
    </message>
    <message>
        <source>Shift+drag</source>
        <translation>Mayús+arrastre</translation>
    </message>
    <message>
        <source>Cancel a drag</source>
        <translation>Cancelar un arrastre</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Autosave failed</source>
        <translation>Falló el autoguardado</translation>
    </message>
    <message numerus="yes">
        <source>The %n oldest steps were dropped to keep the history under %1 MB.</source>
        <translation>
            <numerusform>Se ha descartado %n paso, el más antiguo, para mantener el historial por debajo de %1 MB.</numerusform>
            <numerusform>Se han descartado los %n pasos más antiguos para mantener el historial por debajo de %1 MB.</numerusform>
        </translation>
    </message>
    <message>
        <source>Weights</source>
        <translation>Pesos</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Pincel</translation>
    </message>
    <message>
        <source>Pose mode</source>
        <translation>Modo pose</translation>
    </message>
    <message>
        <source>&amp;Delete Selected Vertices or Faces</source>
        <translation>&amp;Eliminar los vértices o las caras seleccionados</translation>
    </message>
    <message>
        <source>Delete the selected vertices or faces</source>
        <translation>Eliminar los vértices o las caras seleccionados</translation>
    </message>
    <message>
        <source>Transform</source>
        <translation>Transformar</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Grupos</translation>
    </message>
    <message>
        <source>Materials</source>
        <translation>Materiales</translation>
    </message>
    <message>
        <source>Texture Coordinates</source>
        <translation>Coordenadas de textura</translation>
    </message>
</context>
<context>
    <name>marionette::MaterialsPanel</name>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source>Ambient Colour</source>
        <translation>Color ambiente</translation>
    </message>
    <message>
        <source>Diffuse Colour</source>
        <translation>Color difuso</translation>
    </message>
    <message>
        <source>Specular Colour</source>
        <translation>Color especular</translation>
    </message>
    <message>
        <source>Emissive Colour</source>
        <translation>Color emisivo</translation>
    </message>
    <message>
        <source>Choose Texture</source>
        <translation>Elegir textura</translation>
    </message>
    <message>
        <source>Choose Alpha Map</source>
        <translation>Elegir mapa alfa</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tga *.gif)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg *.bmp *.tga *.gif)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos los archivos (*)</translation>
    </message>
    <message>
        <source>%1 is a folder, not an image: choose an image file.</source>
        <translation>%1 es una carpeta, no una imagen: elija un archivo de imagen.</translation>
    </message>
    <message>
        <source>%1 does not exist.</source>
        <translation>%1 no existe.</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nuevo</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Ambient</source>
        <translation>Ambiente</translation>
    </message>
    <message>
        <source>Diffuse</source>
        <translation>Difuso</translation>
    </message>
    <message>
        <source>Specular</source>
        <translation>Especular</translation>
    </message>
    <message>
        <source>Emissive</source>
        <translation>Emisivo</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>Shininess</source>
        <translation>Brillo</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacidad</translation>
    </message>
    <message>
        <source>MS3D&apos;s transparency: 1 is opaque, 0 invisible</source>
        <translation>La transparencia de MS3D: 1 es opaco, 0 invisible</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>Textura</translation>
    </message>
    <message>
        <source>Alpha map</source>
        <translation>Mapa alfa</translation>
    </message>
</context>
<context>
    <name>marionette::ModellingController</name>
    <message>
        <source>Select vertices or faces first (Select menu, Ctrl+2 or Ctrl+3).</source>
        <translation>Seleccione antes vértices o caras (menú Selección, Ctrl+2 o Ctrl+3).</translation>
    </message>
    <message>
        <source>Select at least %1 vertices first.</source>
        <translation>Seleccione antes al menos %1 vértices.</translation>
    </message>
    <message>
        <source>Select faces first (Ctrl+3, then click or drag).</source>
        <translation>Seleccione antes caras (Ctrl+3 y luego haga clic o arrastre).</translation>
    </message>
    <message>
        <source>Select %1 faces first.</source>
        <translation>Seleccione antes %1 caras.</translation>
    </message>
    <message>
        <source>Select the two faces that share the edge to turn.</source>
        <translation>Seleccione las dos caras que comparten la arista que girar.</translation>
    </message>
</context>
<context>
    <name>marionette::MoveJointTool</name>
    <message>
        <source>Move joint</source>
        <translation>Mover articulación</translation>
    </message>
    <message>
        <source>Drag a joint in the front, side or top view to move its pivot; Shift keeps the children in place</source>
        <translation>Arrastre una articulación en la vista frontal, lateral o superior para mover su pivote; con Mayús las hijas se quedan en su sitio</translation>
    </message>
    <message>
        <source>Moving %1 by (%2, %3, %4)</source>
        <translation>Moviendo %1 en (%2, %3, %4)</translation>
    </message>
</context>
<context>
    <name>marionette::OutlinerModel</name>
    <message>
        <source>ball joint</source>
        <translation>articulación de rótula</translation>
    </message>
    <message>
        <source>hinge joint</source>
        <translation>articulación de bisagra</translation>
    </message>
    <message>
        <source>fixed joint</source>
        <translation>articulación fija</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, H-Anim %3)</source>
        <translation>%1 (%2, H-Anim %3)</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>H-Anim name</source>
        <translation>Nombre H-Anim</translation>
    </message>
    <message numerus="yes">
        <source>Reparent %n joints</source>
        <translation>
            <numerusform>Cambiar el padre de %n articulación</numerusform>
            <numerusform>Cambiar el padre de %n articulaciones</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices influenced by %1</source>
        <translation>
            <numerusform>%n vértice influido por %1</numerusform>
            <numerusform>%n vértices influidos por %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Lock the weights of %1: the brush and the weight tools leave them alone</source>
        <translation>Bloquear los pesos de %1: el pincel y las herramientas de pesos no los modifican</translation>
    </message>
    <message>
        <source>Locked weights</source>
        <translation>Pesos bloqueados</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Vértices</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Bloquear</translation>
    </message>
</context>
<context>
    <name>marionette::OutlinerPanel</name>
    <message>
        <source>Select &amp;Children</source>
        <translation>Seleccionar las &amp;hijas</translation>
    </message>
    <message>
        <source>Drag a joint onto another to reparent it; double-click to rename.</source>
        <translation>Arrastre una articulación sobre otra para cambiarle el padre; doble clic para renombrarla.</translation>
    </message>
</context>
<context>
    <name>marionette::PoseActions</name>
    <message>
        <source>&amp;Pose Mode</source>
        <translation>&amp;Modo pose</translation>
    </message>
    <message>
        <source>Pose the skeleton (Rotate tool, IK) instead of editing its rest pivots; the pose stays when you leave</source>
        <translation>Poner el esqueleto en pose (herramienta Rotar, IK) en lugar de editar sus pivotes de reposo; la pose se mantiene al salir</translation>
    </message>
    <message>
        <source>Respect &amp;Limits</source>
        <translation>Respetar los &amp;límites</translation>
    </message>
    <message>
        <source>Keep posed angles within each joint&apos;s DOF limits</source>
        <translation>Mantener los ángulos de pose dentro de los límites de grados de libertad de cada articulación</translation>
    </message>
    <message>
        <source>&amp;Reset Selected Joints</source>
        <translation>&amp;Restablecer las articulaciones seleccionadas</translation>
    </message>
    <message>
        <source>Reset &amp;All Joints</source>
        <translation>Restablecer &amp;todas las articulaciones</translation>
    </message>
    <message>
        <source>&amp;Copy Pose</source>
        <translation>&amp;Copiar la pose</translation>
    </message>
    <message>
        <source>Copy the pose of the selected joints (all joints when none)</source>
        <translation>Copiar la pose de las articulaciones seleccionadas (de todas si no hay ninguna)</translation>
    </message>
    <message>
        <source>&amp;Paste Pose</source>
        <translation>&amp;Pegar la pose</translation>
    </message>
    <message>
        <source>Paste Pose &amp;Mirrored</source>
        <translation>Pegar la pose refle&amp;jada</translation>
    </message>
    <message>
        <source>Paste the copied pose onto the other side (l_ and r_ swapped, mirrored across X)</source>
        <translation>Pegar la pose copiada en el otro lado (l_ y r_ intercambiados, reflejada respecto a X)</translation>
    </message>
    <message>
        <source>Pi&amp;n Joint (IK)</source>
        <translation>Fijar la &amp;articulación (IK)</translation>
    </message>
    <message>
        <source>IK keeps the current joint where it is</source>
        <translation>La IK mantiene la articulación actual donde está</translation>
    </message>
    <message>
        <source>Pin &amp;Feet (IK)</source>
        <translation>Fijar los p&amp;ies (IK)</translation>
    </message>
    <message>
        <source>IK keeps the ankles in place unless you drag a foot</source>
        <translation>La IK mantiene los tobillos en su sitio salvo que arrastre un pie</translation>
    </message>
    <message>
        <source>Ran&amp;dom Pose</source>
        <translation>Pose al&amp;eatoria</translation>
    </message>
    <message>
        <source>Pose the selected joints (all when none) at random within their limits; each use takes the next seed</source>
        <translation>Poner las articulaciones seleccionadas (todas si no hay ninguna) en una pose aleatoria dentro de sus límites; cada uso toma la semilla siguiente</translation>
    </message>
    <message>
        <source>Range of Motion &amp;Preview…</source>
        <translation>&amp;Vista previa del rango de movimiento…</translation>
    </message>
    <message>
        <source>Play one motion of the current joint from its minimum to its maximum and back</source>
        <translation>Reproducir un movimiento de la articulación actual desde su mínimo hasta su máximo y vuelta</translation>
    </message>
    <message>
        <source>Range of Motion to &amp;Keys…</source>
        <translation>Ran&amp;go de movimiento a claves…</translation>
    </message>
    <message>
        <source>Write the sweep of one motion of the current joint as keyframes</source>
        <translation>Escribir el barrido de un movimiento de la articulación actual como fotogramas clave</translation>
    </message>
    <message>
        <source>Show Reac&amp;h Envelope</source>
        <translation>Mostrar la envolvente de alca&amp;nce</translation>
    </message>
    <message>
        <source>Draw where the current joint can reach: random poses of its chain within the limits</source>
        <translation>Dibujar hasta dónde llega la articulación actual: poses aleatorias de su cadena dentro de los límites</translation>
    </message>
    <message>
        <source>Reach Envelope as Voxel &amp;Hull</source>
        <translation>Envolvente de alcance en vó&amp;xeles</translation>
    </message>
    <message>
        <source>Draw the reach envelope as the voxel hull of its samples instead of the point cloud</source>
        <translation>Dibujar la envolvente de alcance como la envolvente de vóxeles de sus muestras en lugar de la nube de puntos</translation>
    </message>
    <message>
        <source>DH C&amp;hain from Selection</source>
        <translation>Cadena &amp;DH a partir de la selección</translation>
    </message>
    <message>
        <source>Show the Denavit-Hartenberg table of the chain from the first selected joint to the last</source>
        <translation>Mostrar la tabla de Denavit-Hartenberg de la cadena que va de la primera articulación seleccionada a la última</translation>
    </message>
    <message>
        <source>Hide DH &amp;Frames</source>
        <translation>&amp;Ocultar los sistemas de referencia DH</translation>
    </message>
    <message>
        <source>&amp;Set Key</source>
        <translation>&amp;Insertar clave</translation>
    </message>
    <message>
        <source>Key the selected joints&apos; pose at the current frame</source>
        <translation>Insertar una clave con la pose de las articulaciones seleccionadas en el fotograma actual</translation>
    </message>
    <message>
        <source>&amp;Delete Key</source>
        <translation>&amp;Eliminar clave</translation>
    </message>
    <message>
        <source>Remove the selected joints&apos; keys at the current frame</source>
        <translation>Quitar las claves de las articulaciones seleccionadas en el fotograma actual</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Reproducir</translation>
    </message>
    <message>
        <source>Play the animation (stopping puts the pose back)</source>
        <translation>Reproducir la animación (al detenerla se recupera la pose)</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>Fotograma &amp;siguiente</translation>
    </message>
    <message>
        <source>P&amp;revious Frame</source>
        <translation>Fotograma &amp;anterior</translation>
    </message>
    <message>
        <source>&amp;Limit Gizmo</source>
        <translation>&amp;Gizmo de límites</translation>
    </message>
    <message>
        <source>Draw the current joint&apos;s DOF limits in the views</source>
        <translation>Dibujar en las vistas los límites de grados de libertad de la articulación actual</translation>
    </message>
    <message>
        <source>Limit Gizmos of All &amp;Joints</source>
        <translation>Gizmos de límites de todas las &amp;articulaciones</translation>
    </message>
    <message>
        <source>P&amp;ose</source>
        <translation>P&amp;ose</translation>
    </message>
    <message>
        <source>&amp;Keyframes</source>
        <translation>&amp;Fotogramas clave</translation>
    </message>
</context>
<context>
    <name>marionette::PoseController</name>
    <message>
        <source>Angle</source>
        <translation>Ángulo</translation>
    </message>
    <message>
        <source>Swing u</source>
        <translation>Balanceo u</translation>
    </message>
    <message>
        <source>Swing v</source>
        <translation>Balanceo v</translation>
    </message>
    <message>
        <source>Twist</source>
        <translation>Torsión</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>Select the joints to reset first.</source>
        <translation>Seleccione antes las articulaciones que restablecer.</translation>
    </message>
    <message numerus="yes">
        <source>Copied the pose of %n joints.</source>
        <translation>
            <numerusform>Se ha copiado la pose de %n articulación.</numerusform>
            <numerusform>Se ha copiado la pose de %n articulaciones.</numerusform>
        </translation>
    </message>
    <message>
        <source>Copy a pose first.</source>
        <translation>Copie antes una pose.</translation>
    </message>
    <message>
        <source>None of the copied joints is in this skeleton.</source>
        <translation>Ninguna de las articulaciones copiadas está en este esqueleto.</translation>
    </message>
    <message numerus="yes">
        <source>Random pose of %n joints (seed %1).</source>
        <translation>
            <numerusform>Pose aleatoria de %n articulación (semilla %1).</numerusform>
            <numerusform>Pose aleatoria de %n articulaciones (semilla %1).</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a joint first.</source>
        <translation>Seleccione antes una articulación.</translation>
    </message>
    <message>
        <source>%1 has no motion to sweep (fixed or locked).</source>
        <translation>%1 no tiene ningún movimiento que barrer (es fija o está bloqueada).</translation>
    </message>
    <message>
        <source>Range of Motion</source>
        <translation>Rango de movimiento</translation>
    </message>
    <message>
        <source>Which motion of %1 should be swept from its minimum to its maximum and back?</source>
        <translation>¿Qué movimiento de %1 se debe barrer desde su mínimo hasta su máximo y vuelta?</translation>
    </message>
    <message>
        <source>%1 has no such motion to sweep.</source>
        <translation>%1 no tiene ese movimiento que barrer.</translation>
    </message>
    <message>
        <source>Finish the current drag or playback first.</source>
        <translation>Termine antes el arrastre o la reproducción actual.</translation>
    </message>
    <message>
        <source>Playing the range of motion of %1.</source>
        <translation>Reproduciendo el rango de movimiento de %1.</translation>
    </message>
    <message>
        <source>Key range of motion of %1</source>
        <translation>Insertar claves del rango de movimiento de %1</translation>
    </message>
    <message numerus="yes">
        <source>Keyed %n frames of %1 from frame %2.</source>
        <translation>
            <numerusform>Se ha insertado %n fotograma clave de %1 desde el fotograma %2.</numerusform>
            <numerusform>Se han insertado %n fotogramas clave de %1 desde el fotograma %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the joint whose reach to show.</source>
        <translation>Seleccione la articulación cuyo alcance quiere mostrar.</translation>
    </message>
    <message>
        <source>No reach envelope for %1: %2</source>
        <translation>No hay envolvente de alcance para %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Reach of %1: voxel hull of %n random poses, %2 (cubic units).</source>
        <translation>
            <numerusform>Alcance de %1: envolvente de vóxeles de %n pose aleatoria, %2 (unidades cúbicas).</numerusform>
            <numerusform>Alcance de %1: envolvente de vóxeles de %n poses aleatorias, %2 (unidades cúbicas).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reach of %1: %n random poses within the limits.</source>
        <translation>
            <numerusform>Alcance de %1: %n pose aleatoria dentro de los límites.</numerusform>
            <numerusform>Alcance de %1: %n poses aleatorias dentro de los límites.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>marionette::PoseEditor</name>
    <message>
        <source>Angle</source>
        <translation>Ángulo</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>Pinned (IK keeps it in place)</source>
        <translation>Fijada (la IK la mantiene en su sitio)</translation>
    </message>
    <message>
        <source>IK chain length</source>
        <translation>Longitud de la cadena IK</translation>
    </message>
    <message>
        <source>up to a pin</source>
        <translation>hasta una fijación</translation>
    </message>
    <message>
        <source>How many joints above the dragged one IK may turn</source>
        <translation>Cuántas articulaciones por encima de la arrastrada puede girar la IK</translation>
    </message>
    <message>
        <source>Pose angle in degrees (within the limits while Respect Limits is on)</source>
        <translation>Ángulo de pose en grados (dentro de los límites mientras Respetar los límites esté activado)</translation>
    </message>
</context>
<context>
    <name>marionette::PoseTool</name>
    <message>
        <source>Rotate joint</source>
        <translation>Rotar articulación</translation>
    </message>
    <message>
        <source>Drag a ring to turn the joint about that axis (Ctrl: 5° steps), the outer ring to turn it freely; drag a hand or foot (Alt: any joint) to pose its chain by IK; Esc cancels</source>
        <translation>Arrastre un anillo para girar la articulación alrededor de ese eje (Ctrl: pasos de 5°) o el anillo exterior para girarla libremente; arrastre una mano o un pie (Alt: cualquier articulación) para poner su cadena en pose por IK; Esc cancela</translation>
    </message>
    <message numerus="yes">
        <source>IK %1: %n joints follow, target reached</source>
        <translation>
            <numerusform>IK %1: sigue %n articulación, objetivo alcanzado</numerusform>
            <numerusform>IK %1: siguen %n articulaciones, objetivo alcanzado</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>IK %1: %n joints, %2 from the target (out of reach: best effort)</source>
        <translation>
            <numerusform>IK %1: %n articulación, a %2 del objetivo (fuera de alcance: mejor aproximación)</numerusform>
            <numerusform>IK %1: %n articulaciones, a %2 del objetivo (fuera de alcance: mejor aproximación)</numerusform>
        </translation>
    </message>
    <message>
        <source>Rotating %1: %2°</source>
        <translation>Rotando %1: %2°</translation>
    </message>
    <message>
        <source>Rotating %1: x %2°, y %3°, z %4°</source>
        <translation>Rotando %1: x %2°, y %3°, z %4°</translation>
    </message>
</context>
<context>
    <name>marionette::PoseWorkspace</name>
    <message>
        <source>Timeline</source>
        <translation>Línea de tiempo</translation>
    </message>
    <message>
        <source>DH Chain</source>
        <translation>Cadena DH</translation>
    </message>
</context>
<context>
    <name>marionette::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Preferencias</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>El del sistema</translation>
    </message>
    <message>
        <source>Autosave every</source>
        <translation>Autoguardado cada</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Never</source>
        <translation>Nunca</translation>
    </message>
    <message>
        <source>Unsaved work is written to a recovery file this often; after a crash Marionette offers to recover it</source>
        <translation>El trabajo sin guardar se escribe en un archivo de recuperación con esta frecuencia; tras un fallo, Marionette ofrece recuperarlo</translation>
    </message>
    <message>
        <source>Smooth edges</source>
        <translation>Bordes suavizados</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automático</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Activado</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Desactivado</translation>
    </message>
    <message>
        <source>Multisampling in the 3D views. Automatic leaves it off on a software OpenGL renderer, where it makes every frame much slower. This computer&apos;s renderer: %1. Takes effect the next time Marionette starts.</source>
        <translation>Multimuestreo en las vistas 3D. En automático queda desactivado con un renderizador OpenGL por software, donde hace mucho más lento cada fotograma. Renderizador de este equipo: %1. Se aplica la próxima vez que se inicie Marionette.</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
</context>
<context>
    <name>marionette::PrimitiveDialog</name>
    <message>
        <source>Add Primitive</source>
        <translation>Añadir primitiva</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <source>GeoSphere</source>
        <translation>Geoesfera</translation>
    </message>
    <message>
        <source>Box</source>
        <translation>Caja</translation>
    </message>
    <message>
        <source>Cylinder</source>
        <translation>Cilindro</translation>
    </message>
    <message>
        <source>Plane</source>
        <translation>Plano</translation>
    </message>
    <message>
        <source>Primitive</source>
        <translation>Primitiva</translation>
    </message>
    <message>
        <source>Slices (around)</source>
        <translation>Segmentos (alrededor)</translation>
    </message>
    <message>
        <source>Stacks (pole to pole)</source>
        <translation>Anillos (de polo a polo)</translation>
    </message>
    <message>
        <source>Subdivisions</source>
        <translation>Subdivisiones</translation>
    </message>
    <message>
        <source>8 vertices, 12 triangles, flat sides.</source>
        <translation>8 vértices, 12 triángulos, caras planas.</translation>
    </message>
    <message>
        <source>Caps</source>
        <translation>Tapas</translation>
    </message>
    <message>
        <source>Sides</source>
        <translation>Lados</translation>
    </message>
    <message>
        <source>Stacks</source>
        <translation>Anillos</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Frontal</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lateral</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Divisions</source>
        <translation>Divisiones</translation>
    </message>
    <message>
        <source>Facing</source>
        <translation>Orientación</translation>
    </message>
    <message>
        <source>Centre</source>
        <translation>Centro</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Tamaño</translation>
    </message>
</context>
<context>
    <name>marionette::PrimitiveTool</name>
    <message>
        <source>Primitive</source>
        <translation>Primitiva</translation>
    </message>
    <message>
        <source>Drag a rectangle in the front, side or top view to make the primitive of Mesh &gt; Add Primitive there</source>
        <translation>Arrastre un rectángulo en la vista frontal, lateral o superior para crear ahí la primitiva de Malla &gt; Añadir primitiva</translation>
    </message>
    <message>
        <source>Drag primitives out in the front, side or top view</source>
        <translation>Crear primitivas arrastrando en la vista frontal, lateral o superior</translation>
    </message>
    <message>
        <source>Drag a larger rectangle to make a primitive</source>
        <translation>Arrastre un rectángulo más grande para crear una primitiva</translation>
    </message>
</context>
<context>
    <name>marionette::ReferenceImagesPanel</name>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Importar…</translation>
    </message>
    <message>
        <source>Import a sketch (PNG, JPEG, BMP) into the front, side or top view</source>
        <translation>Importar un boceto (PNG, JPEG, BMP) en la vista frontal, lateral o superior</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <source>Centre</source>
        <translation>Centro</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Ancho</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacidad</translation>
    </message>
    <message>
        <source>Visible</source>
        <translation>Visible</translation>
    </message>
    <message>
        <source>Locked</source>
        <translation>Bloqueado</translation>
    </message>
    <message>
        <source>A locked sketch cannot be moved or resized</source>
        <translation>Un boceto bloqueado no se puede mover ni cambiar de tamaño</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Frontal</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lateral</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>Horizontal centre in the view&apos;s plane (X for front and top, Z for side)</source>
        <translation>Centro horizontal en el plano de la vista (X en las vistas frontal y superior, Z en la lateral)</translation>
    </message>
    <message>
        <source>Vertical centre in the view&apos;s plane (Y for front and side, Z for top)</source>
        <translation>Centro vertical en el plano de la vista (Y en las vistas frontal y lateral, Z en la superior)</translation>
    </message>
    <message>
        <source>%1 (%2, cannot be shown)</source>
        <translation>%1 (%2, no se puede mostrar)</translation>
    </message>
    <message>
        <source>The image data of %1 cannot be decoded; it is kept in the project but not drawn.</source>
        <translation>Los datos de imagen de %1 no se pueden descodificar; se conservan en el proyecto pero no se dibujan.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1: %2 × %3 pixels</source>
        <translation>%1: %2 × %3 píxeles</translation>
    </message>
    <message>
        <source>This image cannot be decoded (the file was damaged or is not an image). Remove it and import the sketch again.</source>
        <translation>Esta imagen no se puede descodificar (el archivo estaba dañado o no es una imagen). Quítela e importe el boceto de nuevo.</translation>
    </message>
</context>
<context>
    <name>marionette::SelectTool</name>
    <message>
        <source>Select</source>
        <translation>Seleccionar</translation>
    </message>
    <message>
        <source>Click a joint to select it; Ctrl+click adds or removes it; click empty space to clear the selection</source>
        <translation>Haga clic en una articulación para seleccionarla; Ctrl+clic la añade o la quita; clic en un espacio vacío vacía la selección</translation>
    </message>
    <message>
        <source>Click or drag to select vertices; Ctrl adds, Ctrl+Shift removes</source>
        <translation>Haga clic o arrastre para seleccionar vértices; Ctrl añade, Ctrl+Mayús quita</translation>
    </message>
    <message>
        <source>Click or drag to select faces; Ctrl adds, Ctrl+Shift removes</source>
        <translation>Haga clic o arrastre para seleccionar caras; Ctrl añade, Ctrl+Mayús quita</translation>
    </message>
</context>
<context>
    <name>marionette::SelectionController</name>
    <message>
        <source>%1 of %2 joints selected</source>
        <translation>%1 de %2 articulaciones seleccionadas</translation>
    </message>
    <message>
        <source>%1 of %2 vertices selected</source>
        <translation>%1 de %2 vértices seleccionados</translation>
    </message>
    <message>
        <source>%1 of %2 faces selected</source>
        <translation>%1 de %2 caras seleccionadas</translation>
    </message>
</context>
<context>
    <name>marionette::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Atajos de teclado</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Acción</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>Atajo</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
</context>
<context>
    <name>marionette::SkeletonController</name>
    <message>
        <source>Cannot Insert Template</source>
        <translation>No se puede insertar la plantilla</translation>
    </message>
    <message>
        <source>Replace Skeleton</source>
        <translation>Reemplazar el esqueleto</translation>
    </message>
    <message numerus="yes">
        <source>The project already has a skeleton of %n joints. Replace it with %1? The mesh loses its skin weights (Undo brings them back).</source>
        <translation>
            <numerusform>El proyecto ya tiene un esqueleto de %n articulación. ¿Reemplazarlo por %1? La malla pierde sus pesos (Deshacer los recupera).</numerusform>
            <numerusform>El proyecto ya tiene un esqueleto de %n articulaciones. ¿Reemplazarlo por %1? La malla pierde sus pesos (Deshacer los recupera).</numerusform>
        </translation>
    </message>
    <message>
        <source>Replace</source>
        <translation>Reemplazar</translation>
    </message>
    <message>
        <source>Inserted %1</source>
        <translation>Insertada %1</translation>
    </message>
    <message>
        <source>Cannot Place at Origin</source>
        <translation>No se puede colocar en el origen</translation>
    </message>
    <message>
        <source>Placed the model at the H-Anim origin</source>
        <translation>Modelo colocado en el origen H-Anim</translation>
    </message>
    <message>
        <source>Cannot Add Joint</source>
        <translation>No se puede añadir la articulación</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n joints</source>
        <translation>
            <numerusform>Eliminar %n articulación</numerusform>
            <numerusform>Eliminar %n articulaciones</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot Delete Joint</source>
        <translation>No se puede eliminar la articulación</translation>
    </message>
    <message>
        <source>Inserted %1: %2</source>
        <translation>Insertada %1: %2</translation>
    </message>
</context>
<context>
    <name>marionette::SwingTwistEditor</name>
    <message>
        <source>Twist</source>
        <translation>Torsión</translation>
    </message>
    <message>
        <source>Turn about the bone: minimum and maximum</source>
        <translation>Giro alrededor del hueso: mínimo y máximo</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Bloquear</translation>
    </message>
    <message>
        <source>Lock the swing (the bone keeps its direction)</source>
        <translation>Bloquear el balanceo (el hueso mantiene su dirección)</translation>
    </message>
    <message>
        <source>Swing +u</source>
        <translation>Balanceo +u</translation>
    </message>
    <message>
        <source>Swing +v</source>
        <translation>Balanceo +v</translation>
    </message>
    <message>
        <source>Swing −u</source>
        <translation>Balanceo −u</translation>
    </message>
    <message>
        <source>Swing −v</source>
        <translation>Balanceo −v</translation>
    </message>
    <message>
        <source>Largest swing of the bone in this direction (0° to 180°)</source>
        <translation>Balanceo máximo del hueso en esta dirección (de 0° a 180°)</translation>
    </message>
    <message>
        <source>Bone (twist) axis %1, swing axis u %2</source>
        <translation>Eje del hueso (torsión) %1, eje de balanceo u %2</translation>
    </message>
</context>
<context>
    <name>marionette::TimelinePanel</name>
    <message numerus="yes">
        <source>%n keys</source>
        <translation>
            <numerusform>%n clave</numerusform>
            <numerusform>%n claves</numerusform>
        </translation>
    </message>
    <message>
        <source>of</source>
        <translation>de</translation>
    </message>
    <message>
        <source>fps</source>
        <translation>fps</translation>
    </message>
    <message>
        <source>Current frame: drag to scrub</source>
        <translation>Fotograma actual: arrastre para recorrer la animación</translation>
    </message>
    <message>
        <source>Frame count</source>
        <translation>Número de fotogramas</translation>
    </message>
    <message>
        <source>Frames per second</source>
        <translation>Fotogramas por segundo</translation>
    </message>
    <message>
        <source>Keys at the current frame (all joints)</source>
        <translation>Claves en el fotograma actual (todas las articulaciones)</translation>
    </message>
    <message>
        <source>Pose name</source>
        <translation>Nombre de la pose</translation>
    </message>
    <message>
        <source>Pose library: pick a stored pose to go to its frame, or type a name and press Store</source>
        <translation>Biblioteca de poses: elija una pose guardada para ir a su fotograma, o escriba un nombre y pulse Guardar</translation>
    </message>
    <message>
        <source>Store</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <source>Store every joint&apos;s pose under this name (a frame of the timeline)</source>
        <translation>Guardar la pose de todas las articulaciones con este nombre (un fotograma de la línea de tiempo)</translation>
    </message>
</context>
<context>
    <name>marionette::TransformPanel</name>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>Move by</source>
        <translation>Mover en</translation>
    </message>
    <message>
        <source>Rotate by (°)</source>
        <translation>Rotar (°)</translation>
    </message>
    <message>
        <source>Scale by</source>
        <translation>Escalar por</translation>
    </message>
    <message>
        <source>3D cursor</source>
        <translation>Cursor 3D</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <source>To Selection</source>
        <translation>A la selección</translation>
    </message>
    <message>
        <source>Move the 3D cursor to the centre of the selection</source>
        <translation>Mover el cursor 3D al centro de la selección</translation>
    </message>
    <message>
        <source>Pivot</source>
        <translation>Pivote</translation>
    </message>
    <message>
        <source>Selection centre</source>
        <translation>Centro de la selección</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Snap to grid, step</source>
        <translation>Ajustar a la cuadrícula, paso</translation>
    </message>
    <message>
        <source>Extrude by</source>
        <translation>Extruir</translation>
    </message>
    <message>
        <source>Along normals</source>
        <translation>Según las normales</translation>
    </message>
    <message>
        <source>Towards the view</source>
        <translation>Hacia la vista</translation>
    </message>
</context>
<context>
    <name>marionette::TransformTool</name>
    <message>
        <source>Move</source>
        <translation>Mover</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Rotar</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escalar</translation>
    </message>
    <message>
        <source>Drag in any view to move the selected vertices or faces; Esc cancels</source>
        <translation>Arrastre en cualquier vista para mover los vértices o las caras seleccionados; Esc cancela</translation>
    </message>
    <message>
        <source>Drag around the pivot to rotate the selection about the view&apos;s axis; Esc cancels</source>
        <translation>Arrastre alrededor del pivote para rotar la selección alrededor del eje de la vista; Esc cancela</translation>
    </message>
    <message>
        <source>Drag away from the pivot to enlarge the selection, towards it to shrink it; Esc cancels</source>
        <translation>Arrastre alejándose del pivote para agrandar la selección, o hacia él para encogerla; Esc cancela</translation>
    </message>
    <message>
        <source>Nothing to transform: select vertices (Ctrl+2) or faces (Ctrl+3) first</source>
        <translation>Nada que transformar: seleccione antes vértices (Ctrl+2) o caras (Ctrl+3)</translation>
    </message>
    <message numerus="yes">
        <source>Moving %n vertices by (%1, %2, %3)</source>
        <translation>
            <numerusform>Moviendo %n vértice en (%1, %2, %3)</numerusform>
            <numerusform>Moviendo %n vértices en (%1, %2, %3)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Rotating %n vertices by %1°</source>
        <translation>
            <numerusform>Rotando %n vértice %1°</numerusform>
            <numerusform>Rotando %n vértices %1°</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Scaling %n vertices by %1</source>
        <translation>
            <numerusform>Escalando %n vértice por %1</numerusform>
            <numerusform>Escalando %n vértices por %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n vertices</source>
        <translation>
            <numerusform>Mover %n vértice</numerusform>
            <numerusform>Mover %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Rotate %n vertices</source>
        <translation>
            <numerusform>Rotar %n vértice</numerusform>
            <numerusform>Rotar %n vértices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Scale %n vertices</source>
        <translation>
            <numerusform>Escalar %n vértice</numerusform>
            <numerusform>Escalar %n vértices</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>marionette::UvEditorPanel</name>
    <message>
        <source>Select faces (Ctrl+3) to edit their texture coordinates.</source>
        <translation>Seleccione caras (Ctrl+3) para editar sus coordenadas de textura.</translation>
    </message>
    <message numerus="yes">
        <source>%n faces: drag to move, scale or rotate their texture coordinates.</source>
        <translation>
            <numerusform>%n cara: arrastre para mover, escalar o rotar sus coordenadas de textura.</numerusform>
            <numerusform>%n caras: arrastre para mover, escalar o rotar sus coordenadas de textura.</numerusform>
        </translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Mover</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escalar</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Rotar</translation>
    </message>
</context>
<context>
    <name>marionette::VertexTool</name>
    <message>
        <source>Vertex</source>
        <translation>Vértice</translation>
    </message>
    <message>
        <source>Click in a view to put a vertex there, at the depth of the 3D cursor</source>
        <translation>Haga clic en una vista para poner ahí un vértice, a la profundidad del cursor 3D</translation>
    </message>
</context>
<context>
    <name>marionette::ViewportScene</name>
    <message>
        <source>Textured shading draws meshes of up to %L1 triangles; this one has %L2, so it is shown solid.</source>
        <translation>El sombreado con texturas dibuja mallas de hasta %L1 triángulos; esta tiene %L2, así que se muestra sólida.</translation>
    </message>
</context>
<context>
    <name>marionette::WeightPaintTool</name>
    <message>
        <source>Paint weights</source>
        <translation>Pintar pesos</translation>
    </message>
    <message>
        <source>Drag over the mesh to paint the current joint&apos;s weights; Ctrl inverts, F resizes the brush, Escape cancels a stroke</source>
        <translation>Arrastre sobre la malla para pintar los pesos de la articulación actual; Ctrl invierte, F cambia el tamaño del pincel, Esc cancela un trazo</translation>
    </message>
    <message>
        <source>Select the joint to paint first (in the Skeleton panel or a view).</source>
        <translation>Seleccione antes la articulación que pintar (en el panel Esqueleto o en una vista).</translation>
    </message>
</context>
<context>
    <name>marionette::WeightsController</name>
    <message>
        <source>%1: nothing to change.</source>
        <translation>%1: nada que cambiar.</translation>
    </message>
    <message>
        <source>%1: the locked joints leave nothing to change.</source>
        <translation>%1: las articulaciones bloqueadas no dejan nada que cambiar.</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n vertices changed.</source>
        <translation>
            <numerusform>%1: %n vértice cambiado.</numerusform>
            <numerusform>%1: %n vértices cambiados.</numerusform>
        </translation>
    </message>
    <message>
        <source>Select the joint to assign the vertices to first.</source>
        <translation>Seleccione antes la articulación a la que asignar los vértices.</translation>
    </message>
    <message>
        <source>Select the vertices to assign first (Select ▸ Select Vertices).</source>
        <translation>Seleccione antes los vértices que asignar (Selección ▸ Seleccionar vértices).</translation>
    </message>
    <message>
        <source>Assign to %1</source>
        <translation>Asignar a %1</translation>
    </message>
    <message>
        <source>Select the joint to remove the vertices from first.</source>
        <translation>Seleccione antes la articulación de la que quitar los vértices.</translation>
    </message>
    <message>
        <source>Remove from %1</source>
        <translation>Quitar de %1</translation>
    </message>
    <message>
        <source>Normalize weights</source>
        <translation>Normalizar pesos</translation>
    </message>
    <message numerus="yes">
        <source>Limit to %n influences</source>
        <translation>
            <numerusform>Limitar a %n influencia</numerusform>
            <numerusform>Limitar a %n influencias</numerusform>
        </translation>
    </message>
    <message>
        <source>Clean weights below %1 %</source>
        <translation>Limpiar pesos por debajo del %1 %</translation>
    </message>
    <message>
        <source>Quantize weights</source>
        <translation>Cuantizar pesos</translation>
    </message>
    <message>
        <source>Mirror weights left to right</source>
        <translation>Reflejar pesos de izquierda a derecha</translation>
    </message>
    <message>
        <source>Mirror weights right to left</source>
        <translation>Reflejar pesos de derecha a izquierda</translation>
    </message>
    <message>
        <source>Automatic weights need a skeleton: insert an H-Anim template first.</source>
        <translation>Los pesos automáticos necesitan un esqueleto: inserte antes una plantilla H-Anim.</translation>
    </message>
    <message>
        <source>No vertices are selected (turn off &quot;Only the selected vertices&quot; to weight all of them).</source>
        <translation>No hay vértices seleccionados (desactive &quot;Solo los vértices seleccionados&quot; para asignar pesos a todos).</translation>
    </message>
    <message>
        <source>No joints are selected.</source>
        <translation>No hay articulaciones seleccionadas.</translation>
    </message>
    <message>
        <source>Computing bone-heat weights…</source>
        <translation>Calculando pesos por calor de huesos…</translation>
    </message>
    <message>
        <source>Computing envelope weights…</source>
        <translation>Calculando pesos por envolvente…</translation>
    </message>
    <message>
        <source>Automatic weights cancelled; nothing changed.</source>
        <translation>Pesos automáticos cancelados; no ha cambiado nada.</translation>
    </message>
    <message>
        <source>Automatic weights: nothing to change.</source>
        <translation>Pesos automáticos: nada que cambiar.</translation>
    </message>
    <message numerus="yes">
        <source>Automatic weights: %n vertices in %1 s.</source>
        <translation>
            <numerusform>Pesos automáticos: %n vértice en %1 s.</numerusform>
            <numerusform>Pesos automáticos: %n vértices en %1 s.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n loose parts no bone reaches went whole to their nearest joint.</source>
        <translation>
            <numerusform>%n parte suelta a la que no llega ningún hueso ha pasado entera a su articulación más cercana.</numerusform>
            <numerusform>%n partes sueltas a las que no llega ningún hueso han pasado enteras a su articulación más cercana.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Smooth weights (%n passes)</source>
        <translation>
            <numerusform>Suavizar pesos (%n pasada)</numerusform>
            <numerusform>Suavizar pesos (%n pasadas)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>marionette::WeightsPanel</name>
    <message>
        <source>Vertex group of the current joint</source>
        <translation>Grupo de vértices de la articulación actual</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Peso</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Assign</source>
        <translation>Asignar</translation>
    </message>
    <message>
        <source>Give the selected vertices to the current joint with this weight</source>
        <translation>Dar los vértices seleccionados a la articulación actual con este peso</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>Take the selected vertices away from the current joint</source>
        <translation>Quitar los vértices seleccionados de la articulación actual</translation>
    </message>
    <message>
        <source>Above</source>
        <translation>Por encima de</translation>
    </message>
    <message>
        <source>Select Assigned</source>
        <translation>Seleccionar asignados</translation>
    </message>
    <message>
        <source>Select the vertices the current joint moves with more than this weight</source>
        <translation>Seleccionar los vértices que la articulación actual mueve con más de este peso</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>Vértices</translation>
    </message>
    <message>
        <source>Weight tools</source>
        <translation>Herramientas de pesos</translation>
    </message>
    <message>
        <source>Only the selected vertices</source>
        <translation>Solo los vértices seleccionados</translation>
    </message>
    <message>
        <source>Normalize</source>
        <translation>Normalizar</translation>
    </message>
    <message>
        <source>Quantize to %</source>
        <translation>Cuantizar a %</translation>
    </message>
    <message>
        <source>Limit total to</source>
        <translation>Limitar el total a</translation>
    </message>
    <message>
        <source>Clean below</source>
        <translation>Limpiar por debajo de</translation>
    </message>
    <message>
        <source>Smooth</source>
        <translation>Suavizar</translation>
    </message>
    <message>
        <source> passes</source>
        <translation> pasadas</translation>
    </message>
    <message>
        <source>Mirror l_ → r_</source>
        <translation>Reflejar l_ → r_</translation>
    </message>
    <message>
        <source>Mirror r_ → l_</source>
        <translation>Reflejar r_ → l_</translation>
    </message>
    <message>
        <source>Automatic weights</source>
        <translation>Pesos automáticos</translation>
    </message>
    <message>
        <source>Bone heat</source>
        <translation>Calor de huesos</translation>
    </message>
    <message>
        <source>Envelope</source>
        <translation>Envolvente</translation>
    </message>
    <message>
        <source>Bone heat follows the surface (Pinocchio, Blender); envelope goes by the distance to each bone</source>
        <translation>El calor de huesos sigue la superficie (Pinocchio, Blender); la envolvente se guía por la distancia a cada hueso</translation>
    </message>
    <message>
        <source>Only for the selected joints</source>
        <translation>Solo para las articulaciones seleccionadas</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Calcular</translation>
    </message>
    <message>
        <source>Weight the vertices (all, or the selected ones when the tools work on the selection) from the skeleton; one undo step</source>
        <translation>Asignar pesos a los vértices (todos, o los seleccionados cuando las herramientas trabajan sobre la selección) a partir del esqueleto; un solo paso de deshacer</translation>
    </message>
    <message>
        <source>No current joint: select one in the Skeleton panel or a view.</source>
        <translation>No hay articulación actual: seleccione una en el panel Esqueleto o en una vista.</translation>
    </message>
    <message>
        <source>Current joint: %1</source>
        <translation>Articulación actual: %1</translation>
    </message>
    <message>
        <source>Selected vertices: %1 (%2 unweighted)</source>
        <translation>Vértices seleccionados: %1 (%2 sin pesos)</translation>
    </message>
    <message>
        <source>(missing joint)</source>
        <translation>(articulación que falta)</translation>
    </message>
    <message numerus="yes">
        <source>Mean weight over the %n vertices this joint moves; typing a weight gives it to every selected vertex</source>
        <translation>
            <numerusform>Peso medio en el %n vértice que mueve esta articulación; al escribir un peso se da a todos los vértices seleccionados</numerusform>
            <numerusform>Peso medio en los %n vértices que mueve esta articulación; al escribir un peso se da a todos los vértices seleccionados</numerusform>
        </translation>
    </message>
    <message>
        <source>Typing a weight gives it to every selected vertex</source>
        <translation>Al escribir un peso se da a todos los vértices seleccionados</translation>
    </message>
</context>
</TS>
