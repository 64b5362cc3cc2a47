<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR" sourcelanguage="en">
  <context>
    <name>uavcoverage</name>
    <message>
      <source>Base</source>
      <translation>Base</translation>
    </message>
    <message>
      <source>{count} UAV(s), mission time {minutes:.1f} min. UAV Coverage Planner.</source>
      <translation>{count} VANT(s), tempo de missão de {minutes:.1f} min. UAV Coverage Planner.</translation>
    </message>
    <message>
      <source>End of the take-off climb</source>
      <translation>Fim da subida após a decolagem</translation>
    </message>
    <message>
      <source>Start of the landing approach</source>
      <translation>Início da aproximação para pouso</translation>
    </message>
    <message>
      <source>Hold for the landing slot</source>
      <translation>Espera pela vaga de pouso</translation>
    </message>
    <message>
      <source>Lead-in to the next row, camera off</source>
      <translation>Entrada reta para a próxima faixa, câmera desligada</translation>
    </message>
    <message>
      <source>Lead-out of the row, camera off</source>
      <translation>Saída reta da faixa, câmera desligada</translation>
    </message>
    <message>
      <source>Survey area</source>
      <translation>Área do levantamento</translation>
    </message>
    <message>
      <source>Row {row} start, camera on</source>
      <translation>Início da faixa {row}, câmera ligada</translation>
    </message>
    <message>
      <source>Row {row} end, camera off</source>
      <translation>Fim da faixa {row}, câmera desligada</translation>
    </message>
    <message>
      <source>Along row {row}, following the ground, camera on</source>
      <translation>Ao longo da faixa {row}, seguindo o terreno, câmera ligada</translation>
    </message>
    <message>
      <source>Route of {name}</source>
      <translation>Rota de {name}</translation>
    </message>
    <message>
      <source>Launch: {minutes:.1f} min after the start of the mission</source>
      <translation>Lançamento: {minutes:.1f} min após o início da missão</translation>
    </message>
    <message>
      <source>Landing: {minutes:.1f} min</source>
      <translation>Pouso: {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Flight time: {minutes:.1f} min</source>
      <translation>Tempo de voo: {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Battery use: {percent:.0f} %</source>
      <translation>Uso da bateria: {percent:.0f} %</translation>
    </message>
    <message>
      <source>Length: {km:.2f} km</source>
      <translation>Comprimento: {km:.2f} km</translation>
    </message>
    <message>
      <source>Vehicle: {vehicle}</source>
      <translation>Veículo: {vehicle}</translation>
    </message>
    <message>
      <source>Rows in flight order: {rows}</source>
      <translation>Faixas na ordem de voo: {rows}</translation>
    </message>
    <message>
      <source>Lead-in to row {row}, camera off</source>
      <translation>Entrada reta para a faixa {row}, câmera desligada</translation>
    </message>
    <message>
      <source>Lead-out of row {row}, camera off</source>
      <translation>Saída reta da faixa {row}, câmera desligada</translation>
    </message>
    <message>
      <source>ETA: {minutes:.1f} min</source>
      <translation>Chegada prevista (ETA): {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Altitude: {metres:.1f} m above the launch point</source>
      <translation>Altura: {metres:.1f} m acima do ponto de lançamento</translation>
    </message>
    <message>
      <source>Sortie {s}: {start:.1f}–{end:.1f} min</source>
      <translation>Voo {s}: {start:.1f}–{end:.1f} min</translation>
    </message>
    <message>
      <source>UAV {k} — {name}</source>
      <translation>VANT {k} — {name}</translation>
    </message>
    <message>
      <source>fixed-wing</source>
      <translation>asa fixa</translation>
    </message>
    <message>
      <source>multirotor</source>
      <translation>multirrotor</translation>
    </message>
    <message>
      <source>Speed: {speed:.1f} m/s</source>
      <translation>Velocidade: {speed:.1f} m/s</translation>
    </message>
    <message>
      <source>Colour {colour} is not of the form #rrggbb (for example #e41a1c).</source>
      <translation>A cor {colour} não está no formato #rrggbb (por exemplo, #e41a1c).</translation>
    </message>
    <message>
      <source>Colour opacity must be between 0 and 255, got {alpha}.</source>
      <translation>A opacidade da cor deve estar entre 0 e 255; foi recebido {alpha}.</translation>
    </message>
    <message>
      <source>Unknown AUTOPILOT "{name}": choose ardupilot or px4.</source>
      <translation>AUTOPILOT desconhecido "{name}": escolha ardupilot ou px4.</translation>
    </message>
    <message>
      <source>{name} covers no row: there is no mission to write.</source>
      <translation>{name} não cobre nenhuma faixa: não há missão para gravar.</translation>
    </message>
    <message>
      <source>{name} has no flight time or length, so its cruise speed is unknown: give the speed.</source>
      <translation>{name} não tem tempo de voo nem comprimento, então sua velocidade de cruzeiro é desconhecida: informe a velocidade.</translation>
    </message>
    <message>
      <source>mission</source>
      <translation>missão</translation>
    </message>
    <message>
      <source>The route of {name} must start and end at the base.</source>
      <translation>A rota de {name} deve começar e terminar na base.</translation>
    </message>
    <message>
      <source>Could not write {path} ({reason}). Choose a folder that exists and that you may write to.</source>
      <translation>Não foi possível gravar {path} ({reason}). Escolha uma pasta que exista e na qual você tenha permissão de escrita.</translation>
    </message>
    <message>
      <source>Point ({lon}, {lat}) is not a WGS84 longitude/latitude in degrees: reproject to EPSG:4326 before exporting.</source>
      <translation>O ponto ({lon}, {lat}) não está em longitude/latitude WGS84 em graus: reprojete para EPSG:4326 antes de exportar.</translation>
    </message>
    <message>
      <source>only at the start and the end</source>
      <translation>apenas no início e no fim</translation>
    </message>
    <message>
      <source>only right after the take-off</source>
      <translation>apenas logo após a decolagem</translation>
    </message>
    <message>
      <source>only right before the landing</source>
      <translation>apenas logo antes do pouso</translation>
    </message>
    <message>
      <source>The route of {name} has a {kind} waypoint ({seq}) among its rows: a {kind} waypoint comes {where}.</source>
      <translation>A rota de {name} tem um ponto de passagem {kind} ({seq}) entre as suas faixas: um ponto de passagem {kind} vem {where}.</translation>
    </message>
    <message>
      <source>The route of {name} must fly each row from its row_start straight to its row_end.</source>
      <translation>A rota de {name} deve percorrer cada faixa em linha reta, do seu row_start até o seu row_end.</translation>
    </message>
    <message>
      <source>An area ring needs at least three distinct corners.</source>
      <translation>Um anel da área precisa de pelo menos três vértices distintos.</translation>
    </message>
    <message>
      <source>Waypoint {seq} is of kind {kind}; it must be one of {kinds}.</source>
      <translation>O ponto de passagem {seq} é do tipo {kind}; ele deve ser um de {kinds}.</translation>
    </message>
    <message>
      <source>Waypoint {seq} starts or ends a row but names no row.</source>
      <translation>O ponto de passagem {seq} inicia ou termina uma faixa, mas não indica qual faixa.</translation>
    </message>
    <message>
      <source>Waypoint {seq} has no valid altitude.</source>
      <translation>O ponto de passagem {seq} não tem uma altura válida.</translation>
    </message>
    <message>
      <source>The route of {name}: {kind} waypoint {seq} names row {other}, but leads into or out of row {row}.</source>
      <translation>Rota de {name}: o ponto de passagem {kind} {seq} indica a faixa {other}, mas é a entrada reta ou a saída reta da faixa {row}.</translation>
    </message>
    <message>
      <source>UAV numbers start at 1, got {k}.</source>
      <translation>A numeração dos VANTs começa em 1, mas foi recebido {k}.</translation>
    </message>
    <message>
      <source>Colour {colour} of {name} is not of the form #rrggbb.</source>
      <translation>A cor {colour} de {name} não está no formato #rrggbb.</translation>
    </message>
    <message>
      <source>{name} is of vehicle type "{vehicle}": it must be fixed_wing or multirotor.</source>
      <translation>{name} é do tipo de veículo "{vehicle}": ele deve ser fixed_wing ou multirotor.</translation>
    </message>
    <message>
      <source>The speed of {name} must be more than 0 m/s, got {value}.</source>
      <translation>A velocidade de {name} deve ser maior que 0 m/s; foi recebido {value}.</translation>
    </message>
    <message>
      <source>The photo trigger distance must be more than 0 m, got {value}.</source>
      <translation>A distância de disparo da câmera deve ser maior que 0 m; foi recebido {value}.</translation>
    </message>
    <message>
      <source>The launch point's elevation must be a number of metres, got {value}.</source>
      <translation>A elevação do ponto de lançamento deve ser um número de metros; veio {value}.</translation>
    </message>
    <message>
      <source>The cruise speed must be more than 0 m/s, got {value}.</source>
      <translation>A velocidade de cruzeiro deve ser maior que 0 m/s; foi recebido {value}.</translation>
    </message>
    <message>
      <source>The flown line of {name} has a point without a valid height.</source>
      <translation>A linha voada de {name} tem um ponto sem altura válida.</translation>
    </message>
    <message>
      <source>Rows at several heights need the fixed wing's TURN_RADIUS (more than 0 m): it circles to climb or descend where the way between them is too short.</source>
      <translation>Faixas em várias alturas exigem o TURN_RADIUS da asa fixa (mais de 0 m): ela circula para subir ou descer onde o caminho entre elas é curto demais.</translation>
    </message>
    <message>
      <source>MAX_BANK must be more than 0° and less than 90°.</source>
      <translation>MAX_BANK deve ser maior que 0° e menor que 90°.</translation>
    </message>
    <message>
      <source>{parameter} must be zero or more {unit}.</source>
      <translation>{parameter} deve ser de zero ou mais {unit}.</translation>
    </message>
    <message>
      <source>{parameter} must be more than 0 {unit}.</source>
      <translation>{parameter} deve ser maior que 0 {unit}.</translation>
    </message>
    <message>
      <source>The transit altitude must be at least the flight altitude.</source>
      <translation>A altitude de trânsito deve ser pelo menos a altitude de voo.</translation>
    </message>
    <message>
      <source>Transit layers need the fixed wing's TURN_RADIUS (more than 0 m): it circles to change layers where the way is too short.</source>
      <translation>As camadas de trânsito precisam do TURN_RADIUS da asa fixa (mais de 0 m): ela circula para mudar de camada onde o trajeto é curto demais.</translation>
    </message>
    <message>
      <source>LANDING_HEADING must be a number of degrees, or left empty.</source>
      <translation>LANDING_HEADING deve ser um número de graus ou ficar vazio.</translation>
    </message>
    <message>
      <source>Unknown VEHICLE_TYPE "{name}": choose fixed_wing or multirotor.</source>
      <translation>VEHICLE_TYPE desconhecido "{name}": escolha fixed_wing ou multirotor.</translation>
    </message>
    <message>
      <source>INPUT has no polygon with an area: every geometry is empty, null or of zero area. Choose a polygon layer (or select at least one polygon).</source>
      <translation>INPUT não tem nenhum polígono com área: todas as geometrias são vazias, nulas ou de área zero. Escolha uma camada de polígonos (ou selecione pelo menos um polígono).</translation>
    </message>
    <message>
      <source>INPUT spans {across:.4g} km: a UAV survey covers a few kilometres, at most {limit:g} km. Check the layer's coordinates and CRS, or split the area.</source>
      <translation>INPUT se estende por {across:.4g} km: um levantamento com VANT cobre alguns quilômetros, no máximo {limit:g} km. Confira as coordenadas e o SRC da camada, ou divida a área.</translation>
    </message>
    <message>
      <source>Feature {index} had an invalid geometry ({reason}); it was repaired.</source>
      <translation>A feição {index} tinha uma geometria inválida ({reason}); ela foi corrigida.</translation>
    </message>
    <message>
      <source>no FRONT_OVERLAP is low enough at this speed</source>
      <translation>nenhuma FRONT_OVERLAP é baixa o bastante nesta velocidade</translation>
    </message>
    <message>
      <source>ALTITUDE must be more than 0 m above the ground.</source>
      <translation>ALTITUDE deve ser maior que 0 m acima do solo.</translation>
    </message>
    <message>
      <source>Photo spacing {spacing:.1f} m along the rows (front overlap {overlap:g} %), from a 4:3 image shape: give SENSOR_HEIGHT or IMAGE_WIDTH and IMAGE_HEIGHT for your camera's exact shape.</source>
      <translation>Espaçamento entre fotos de {spacing:.1f} m ao longo das faixas (sobreposição frontal de {overlap:g} %), a partir de um formato de imagem 4:3: informe SENSOR_HEIGHT ou IMAGE_WIDTH e IMAGE_HEIGHT para o formato exato da sua câmera.</translation>
    </message>
    <message>
      <source>TARGET_GSD must be more than 0 cm per pixel, or left empty.</source>
      <translation>TARGET_GSD deve ser maior que 0 cm por pixel, ou ficar vazio.</translation>
    </message>
    <message>
      <source>TARGET_GSD needs the image width in pixels to find the altitude: choose a CAMERA preset or give IMAGE_WIDTH, or leave TARGET_GSD empty and give ALTITUDE.</source>
      <translation>TARGET_GSD precisa da largura da imagem em pixels para achar a altura: escolha uma predefinição em CAMERA ou informe IMAGE_WIDTH, ou deixe TARGET_GSD vazio e informe ALTITUDE.</translation>
    </message>
    <message>
      <source>ALTITUDE is empty and TARGET_GSD too: flying at {altitude:g} m above the ground.</source>
      <translation>ALTITUDE está vazio e TARGET_GSD também: voando a {altitude:g} m acima do solo.</translation>
    </message>
    <message>
      <source>SPEED must be more than 0 m/s.</source>
      <translation>SPEED deve ser maior que 0 m/s.</translation>
    </message>
    <message>
      <source>SENSOR_WIDTH must be more than 0 mm (the camera sensor's width).</source>
      <translation>SENSOR_WIDTH deve ser maior que 0 mm (a largura do sensor da câmera).</translation>
    </message>
    <message>
      <source>FOCAL_LENGTH must be more than 0 mm (the lens focal length).</source>
      <translation>FOCAL_LENGTH deve ser maior que 0 mm (a distância focal da lente).</translation>
    </message>
    <message>
      <source>SENSOR_HEIGHT must be more than 0 mm, or left empty.</source>
      <translation>SENSOR_HEIGHT deve ser maior que 0 mm ou ficar vazio.</translation>
    </message>
    <message>
      <source>IMAGE_WIDTH must be more than 0 pixels, or left empty.</source>
      <translation>IMAGE_WIDTH deve ser maior que 0 pixels ou ficar vazio.</translation>
    </message>
    <message>
      <source>IMAGE_HEIGHT must be more than 0 pixels, or left empty.</source>
      <translation>IMAGE_HEIGHT deve ser maior que 0 pixels ou ficar vazio.</translation>
    </message>
    <message>
      <source>Photo spacing {spacing:.1f} m along the rows (front overlap {overlap:g} %), from the sensor height SENSOR_HEIGHT = {height:g} mm.</source>
      <translation>Espaçamento entre fotos de {spacing:.1f} m ao longo das faixas (sobreposição frontal de {overlap:g} %), a partir da altura do sensor SENSOR_HEIGHT = {height:g} mm.</translation>
    </message>
    <message>
      <source>Photo spacing {spacing:.1f} m along the rows (front overlap {overlap:g} %), from the image shape IMAGE_WIDTH × IMAGE_HEIGHT = {width} × {height} px (a sensor {sensor:.2f} mm high).</source>
      <translation>Espaçamento entre fotos de {spacing:.1f} m ao longo das faixas (sobreposição frontal de {overlap:g} %), a partir do formato da imagem IMAGE_WIDTH × IMAGE_HEIGHT = {width} × {height} px (um sensor de {sensor:.2f} mm de altura).</translation>
    </message>
    <message>
      <source>{parameter} must be from 0 to less than 100 % (it is {value}).</source>
      <translation>{parameter} deve ser maior ou igual a 0 e menor que 100 % (valor informado: {value}).</translation>
    </message>
    <message>
      <source>Altitude {altitude:g} m above the ground (ALTITUDE), which agrees with the TARGET_GSD of {gsd:g} cm per pixel.</source>
      <translation>Altura de {altitude:g} m acima do solo (ALTITUDE), que concorda com o TARGET_GSD de {gsd:g} cm por pixel.</translation>
    </message>
    <message>
      <source>or lower FRONT_OVERLAP to {overlap:g} % or less at this speed</source>
      <translation>ou reduza FRONT_OVERLAP para {overlap:g} % ou menos nesta velocidade</translation>
    </message>
    <message>
      <source>The camera would have to take a photo every {interval:.2f} s (photos {spacing:.1f} m apart at SPEED {speed:g} m/s, FRONT_OVERLAP {front:g} %), but it needs at least {minimum:g} s between photos, so the front overlap would not hold. Fly at {fastest:g} m/s or slower (SPEED), {overlap_text}, or fly higher.</source>
      <translation>A câmera teria de tirar uma foto a cada {interval:.2f} s (fotos a {spacing:.1f} m uma da outra com SPEED {speed:g} m/s, FRONT_OVERLAP {front:g} %), mas ela precisa de pelo menos {minimum:g} s entre fotos, então a sobreposição frontal não se manteria. Voe a {fastest:g} m/s ou mais devagar (SPEED), {overlap_text}, ou voe mais alto.</translation>
    </message>
    <message>
      <source>The photos would be {spacing:.3g} m apart along the rows: check SENSOR_HEIGHT (mm), FOCAL_LENGTH (mm), ALTITUDE (m) and FRONT_OVERLAP (%).</source>
      <translation>As fotos ficariam a {spacing:.3g} m uma da outra ao longo das faixas: verifique SENSOR_HEIGHT (mm), FOCAL_LENGTH (mm), ALTITUDE (m) e FRONT_OVERLAP (%).</translation>
    </message>
    <message>
      <source>Altitude {altitude:g} m above the ground (ALTITUDE).</source>
      <translation>Altura de {altitude:g} m acima do solo (ALTITUDE).</translation>
    </message>
    <message>
      <source>Altitude {altitude:.1f} m above the ground, for the TARGET_GSD of {gsd:g} cm per pixel.</source>
      <translation>Altura de {altitude:.1f} m acima do solo, para o TARGET_GSD de {gsd:g} cm por pixel.</translation>
    </message>
    <message>
      <source>ALTITUDE and TARGET_GSD disagree: with this camera a GSD of {gsd:g} cm per pixel needs {wanted:.1f} m, but ALTITUDE is {altitude:g} m, which gives {gives:.2f} cm per pixel. Leave ALTITUDE empty to fly the GSD, or TARGET_GSD empty to fly the altitude.</source>
      <translation>ALTITUDE e TARGET_GSD discordam: com esta câmera, um GSD de {gsd:g} cm por pixel exige {wanted:.1f} m, mas ALTITUDE é {altitude:g} m, o que dá {gives:.2f} cm por pixel. Deixe ALTITUDE vazio para voar pelo GSD, ou TARGET_GSD vazio para voar pela altura.</translation>
    </message>
    <message>
      <source>SENSOR_HEIGHT ({height:g} mm) does not match the image shape IMAGE_WIDTH × IMAGE_HEIGHT ({width} × {image_height} px), which makes the sensor {shaped:.2f} mm high: they differ by more than {tolerance:g} %, so the photo spacing would be wrong. Check both on the camera's data sheet and in its image settings (a 16:9 or 3:2 image on a 4:3 sensor uses only part of the sensor), or leave SENSOR_HEIGHT empty to space the photos by the image shape.</source>
      <translation>SENSOR_HEIGHT ({height:g} mm) não corresponde ao formato da imagem IMAGE_WIDTH × IMAGE_HEIGHT ({width} × {image_height} px), que dá ao sensor {shaped:.2f} mm de altura: os dois diferem em mais de {tolerance:g} %, então o espaçamento entre fotos ficaria errado. Confira ambos na ficha técnica da câmera e nas suas configurações de imagem (uma imagem 16:9 ou 3:2 num sensor 4:3 usa só parte do sensor), ou deixe SENSOR_HEIGHT vazio para espaçar as fotos pelo formato da imagem.</translation>
    </message>
    <message>
      <source> Use a point for decimals.</source>
      <translation> Use ponto para as casas decimais.</translation>
    </message>
    <message>
      <source>Camera: {label} (CAMERA={id})</source>
      <translation>Câmera: {label} (CAMERA={id})</translation>
    </message>
    <message>
      <source>Camera: custom (CAMERA={id})</source>
      <translation>Câmera: personalizada (CAMERA={id})</translation>
    </message>
    <message>
      <source>{column} must be more than 0 (it is {text}).</source>
      <translation>{column} deve ser maior que 0 (o valor é {text}).</translation>
    </message>
    <message>
      <source>{column} is empty.</source>
      <translation>{column} está vazio.</translation>
    </message>
    <message>
      <source>{column} must be a whole number of pixels (it is {text}).</source>
      <translation>{column} deve ser um número inteiro de pixels (o valor é {text}).</translation>
    </message>
    <message>
      <source>the id "{id}" must be lower-case letters, digits, '_' or '-' (and not "{custom}"), so that it can be typed on a command line.</source>
      <translation>o id "{id}" deve conter letras minúsculas, algarismos, '_' ou '-' (e não ser "{custom}"), para que possa ser digitado numa linha de comando.</translation>
    </message>
    <message>
      <source>Camera table {path}, line {line}: {problem} That camera is left out; correct the line and reload the plugin to offer it.</source>
      <translation>Tabela de câmeras {path}, linha {line}: {problem} Essa câmera fica de fora; corrija a linha e recarregue o complemento para oferecê-la.</translation>
    </message>
    <message>
      <source>Camera "{id}" from {origin} replaces the bundled preset "{label}".</source>
      <translation>A câmera "{id}" de {origin} substitui a predefinição incluída "{label}".</translation>
    </message>
    <message>
      <source>Camera table {path} is empty: write the header line {header} first.</source>
      <translation>A tabela de câmeras {path} está vazia: escreva primeiro a linha de cabeçalho {header}.</translation>
    </message>
    <message>
      <source>Camera table {path} is not a valid CSV file ({error}): the cameras after that point are not offered.</source>
      <translation>A tabela de câmeras {path} não é um arquivo CSV válido ({error}): as câmeras a partir desse ponto não são oferecidas.</translation>
    </message>
    <message>
      <source>Choose a camera in CAMERA (for example CAMERA=p4pro, or elph130 for the paper's Canon PowerShot ELPH 130, the former default) or give {missing}: the row spacing needs the sensor width and the focal length.</source>
      <translation>Escolha uma câmera em CAMERA (por exemplo CAMERA=p4pro, ou elph130 para a Canon PowerShot ELPH 130 do artigo, o antigo padrão) ou informe {missing}: o espaçamento entre faixas precisa da largura do sensor e da distância focal.</translation>
    </message>
    <message>
      <source>{column} is "{text}", not a number.</source>
      <translation>{column} é "{text}", não um número.</translation>
    </message>
    <message>
      <source>Camera table {path} could not be read ({error}): its cameras are not offered. Save it as UTF-8 text.</source>
      <translation>A tabela de câmeras {path} não pôde ser lida ({error}): as suas câmeras não são oferecidas. Salve-a como texto UTF-8.</translation>
    </message>
    <message>
      <source>Camera table {path}, line 1: the header lacks the column(s) {missing}; it must be {header}. No camera of this file is offered.</source>
      <translation>Tabela de câmeras {path}, linha 1: falta(m) no cabeçalho a(s) coluna(s) {missing}; ele deve ser {header}. Nenhuma câmera deste arquivo é oferecida.</translation>
    </message>
    <message>
      <source>the id "{id}" is already used above in this file.</source>
      <translation>o id "{id}" já foi usado acima neste arquivo.</translation>
    </message>
    <message>
      <source>{name} {value:g} (given, over the preset's {preset:g})</source>
      <translation>{name} {value:g} (informado, no lugar do {preset:g} da predefinição)</translation>
    </message>
    <message>
      <source>{name} {value:g} (given)</source>
      <translation>{name} {value:g} (informado)</translation>
    </message>
    <message>
      <source>{name} {value:g} (preset)</source>
      <translation>{name} {value:g} (predefinição)</translation>
    </message>
    <message>
      <source>The INPUT area lies outside what its CRS can transform; check the layer's CRS.</source>
      <translation>A área INPUT fica fora do domínio que o seu SRC consegue transformar; verifique o SRC da camada.</translation>
    </message>
    <message>
      <source>The INPUT area is empty: select or draw at least one polygon.</source>
      <translation>A área INPUT está vazia: selecione ou desenhe pelo menos um polígono.</translation>
    </message>
    <message>
      <source>The INPUT layer's CRS ({crs}) cannot carry the area at {lon:.4f}°, {lat:.4f}°: a point sent to it and back moves by {error:.3g} m, so the plan's results could not be written back where they belong. Assign the layer the CRS its coordinates are really in, or reproject it to {metric}.</source>
      <translation>O SRC da camada INPUT ({crs}) não comporta a área em {lon:.4f}°, {lat:.4f}°: um ponto enviado a ele e de volta se desloca {error:.3g} m, então os resultados do plano não poderiam ser gravados de volta no lugar certo. Atribua à camada o SRC em que as suas coordenadas realmente estão, ou reprojete-a para {metric}.</translation>
    </message>
    <message>
      <source>The CRS of the INPUT layer is not understood ({reason}); assign the layer a valid CRS.</source>
      <translation>O SRC da camada INPUT não foi reconhecido ({reason}); atribua à camada um SRC válido.</translation>
    </message>
    <message>
      <source>The INPUT area spans {width:.0f}° of longitude, even read across the antimeridian: no UAV survey covers that much. Check the layer's coordinates and CRS, or split the area into fields a few kilometres across.</source>
      <translation>A área INPUT se estende por {width:.0f}° de longitude, mesmo lida através do antimeridiano: nenhum levantamento com VANT cobre tanto. Confira as coordenadas e o SRC da camada, ou divida a área em talhões de alguns quilômetros.</translation>
    </message>
    <message>
      <source>The INPUT layer's CRS ({crs}) is meant for {where}, but the area lies at {lon:.4f}°, {lat:.4f}°, outside it. The plan is made, but check that the coordinates really belong to that CRS; if not, assign the right one to the layer.</source>
      <translation>O SRC da camada INPUT ({crs}) é feito para {where}, mas a área fica em {lon:.4f}°, {lat:.4f}°, fora dele. O plano é feito, mas confira se as coordenadas realmente pertencem a esse SRC; se não, atribua o correto à camada.</translation>
    </message>
    <message>
      <source>The INPUT area has no surface (zero area): give a polygon that encloses ground.</source>
      <translation>A área INPUT não tem superfície (área zero): forneça um polígono que delimite uma área no terreno.</translation>
    </message>
    <message>
      <source>The image footprint must be more than 0 m wide: check ALTITUDE and the camera.</source>
      <translation>A largura imageada deve ser maior que 0 m: verifique ALTITUDE e a câmera.</translation>
    </message>
    <message>
      <source>No sweep line crosses the area: its parts lie between the lines. Lower ALTITUDE or SIDE_OVERLAP, or choose another SWEEP_ANGLE.</source>
      <translation>Nenhuma linha de varredura cruza a área: suas partes ficam entre as linhas. Reduza ALTITUDE ou SIDE_OVERLAP, ou escolha outro SWEEP_ANGLE.</translation>
    </message>
    <message>
      <source>No INPUT area was given: select a polygon layer.</source>
      <translation>Nenhuma área INPUT foi informada: selecione uma camada de polígonos.</translation>
    </message>
    <message>
      <source>The INPUT area has coordinates that are not numbers.</source>
      <translation>A área INPUT tem coordenadas que não são números.</translation>
    </message>
    <message>
      <source>SWEEP_ANGLE must be a number of degrees clockwise from north.</source>
      <translation>SWEEP_ANGLE deve ser um número de graus no sentido horário a partir do norte.</translation>
    </message>
    <message>
      <source>The area needs {count:.0f} rows with a {footprint:.1f} m wide image footprint, more than the limit of {limit}. A higher ALTITUDE, less SIDE_OVERLAP or a smaller area fixes it.</source>
      <translation>A área precisa de {count:.0f} faixas com uma largura imageada de {footprint:.1f} m, mais que o limite de {limit}. Uma ALTITUDE maior, menos SIDE_OVERLAP ou uma área menor resolve isso.</translation>
    </message>
    <message>
      <source>AREA_MODE must be "exact" or "hull", not "{mode}".</source>
      <translation>AREA_MODE deve ser "exact" ou "hull", e não "{mode}".</translation>
    </message>
    <message>
      <source>The area is only {width:.1f} m wide across the rows, no more than one image strip ({strip:.1f} m with the side overlap): one row covers it.</source>
      <translation>A área tem apenas {width:.1f} m de largura na direção transversal às faixas, não mais que a largura de uma imagem ({strip:.1f} m com a sobreposição lateral): uma única faixa a cobre.</translation>
    </message>
    <message>
      <source>The INPUT area must be a polygon, not a {kind}.</source>
      <translation>A área INPUT deve ser um polígono, e não do tipo {kind}.</translation>
    </message>
    <message>
      <source>The area's geometry was invalid ({reason}); it was repaired.</source>
      <translation>A geometria da área era inválida ({reason}); ela foi corrigida.</translation>
    </message>
    <message>
      <source>The crew's schedule lists a task twice.</source>
      <translation>A escala da equipe lista uma tarefa duas vezes.</translation>
    </message>
    <message>
      <source>A setup or swap has no operator 1 … {count}.</source>
      <translation>Uma preparação ou troca não tem operador 1 … {count}.</translation>
    </message>
    <message>
      <source>Two take-offs are less than {interval:g} s apart.</source>
      <translation>Duas decolagens estão a menos de {interval:g} s uma da outra.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s}: no {task} before it.</source>
      <translation>VANT {k}, surtida {s}: sem {task} antes dela.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s}: the {task} takes {took:.1f} s, not {duration:.1f} s.</source>
      <translation>VANT {k}, surtida {s}: a tarefa {task} leva {took:.1f} s, e não {duration:.1f} s.</translation>
    </message>
    <message>
      <source>UAV {k}: the swap before sortie {s} starts before it has landed.</source>
      <translation>VANT {k}: a troca antes da surtida {s} começa antes de ele ter pousado.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s} takes off before its {task} is done.</source>
      <translation>VANT {k}, a surtida {s} decola antes de terminar a sua tarefa {task}.</translation>
    </message>
    <message>
      <source>Operator {operator} starts a task for UAV {k} at {minute:.2f} min before finishing the one before.</source>
      <translation>O operador {operator} começa uma tarefa do VANT {k} em {minute:.2f} min antes de terminar a anterior.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s}: the schedule's {task} is not the route's.</source>
      <translation>VANT {k}, surtida {s}: a tarefa {task} da escala não é a da rota.</translation>
    </message>
    <message>
      <source>UAV {k} flies {count} sorties with {batteries} batteries and no charger.</source>
      <translation>O VANT {k} voa {count} surtidas com {batteries} baterias e nenhum carregador.</translation>
    </message>
    <message>
      <source>Charger {charger} charges two batteries at once.</source>
      <translation>O carregador {charger} carrega duas baterias ao mesmo tempo.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s} flies battery {battery}, not its turn's.</source>
      <translation>VANT {k}, a surtida {s} voa com a bateria {battery}, e não com a da sua vez.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s} flies a battery that was never charged.</source>
      <translation>VANT {k}, a surtida {s} voa com uma bateria que nunca foi carregada.</translation>
    </message>
    <message>
      <source>UAV {k}, sortie {s}: its battery is not charged between its landing and its swap.</source>
      <translation>VANT {k}, voo {s}: sua bateria não é carregada entre o seu pouso e a sua troca.</translation>
    </message>
    <message>
      <source>The fleet is empty: give at least one UAV.</source>
      <translation>A frota está vazia: informe pelo menos um VANT.</translation>
    </message>
    <message>
      <source>OPERATORS must be at least 1 (the people preparing UAVs).</source>
      <translation>OPERATORS deve ser pelo menos 1 (as pessoas que preparam os VANTs).</translation>
    </message>
    <message>
      <source>SETUP_TIME must be zero or more minutes.</source>
      <translation>SETUP_TIME deve ser de zero ou mais minutos.</translation>
    </message>
    <message>
      <source>LAUNCH_INTERVAL must be zero or more seconds.</source>
      <translation>LAUNCH_INTERVAL deve ser de zero ou mais segundos.</translation>
    </message>
    <message>
      <source>SWAP_TIME must be zero or more minutes.</source>
      <translation>SWAP_TIME deve ser zero ou mais minutos.</translation>
    </message>
    <message>
      <source>CHARGERS must be zero or more.</source>
      <translation>CHARGERS deve ser zero ou mais.</translation>
    </message>
    <message>
      <source>CHARGE_TIME must be more than 0 minutes when there are CHARGERS.</source>
      <translation>CHARGE_TIME deve ser mais de 0 minutos quando há CHARGERS.</translation>
    </message>
    <message>
      <source>MAX_UAVS must be at least 1.</source>
      <translation>MAX_UAVS deve ser pelo menos 1.</translation>
    </message>
    <message>
      <source>Speed of {name} must be more than 0 m/s.</source>
      <translation>A velocidade de {name} deve ser maior que 0 m/s.</translation>
    </message>
    <message>
      <source>Maximum flight time of {name} must be more than 0 min.</source>
      <translation>O tempo máximo de voo de {name} deve ser maior que 0 min.</translation>
    </message>
    <message>
      <source>{name} needs at least one charged battery (BATTERIES, or the fleet table's batteries column).</source>
      <translation>{name} precisa de pelo menos uma bateria carregada (BATTERIES, ou a coluna batteries da tabela da frota).</translation>
    </message>
    <message>
      <source>BATTERY_RESERVE of {name} must be from 0 % to less than 100 %.</source>
      <translation>BATTERY_RESERVE de {name} deve ser maior ou igual a 0 % e menor que 100 %.</translation>
    </message>
    <message>
      <source>UAV {k}: its line has {times} vertex times for {points} vertices.</source>
      <translation>VANT {k}: a sua linha tem {times} tempos de vértice para {points} vértices.</translation>
    </message>
    <message>
      <source>UAV {k}: the times along its line do not run from take-off to landing.</source>
      <translation>VANT {k}: os tempos ao longo da sua linha não vão da decolagem ao pouso.</translation>
    </message>
    <message>
      <source>UAV {k}: a waypoint's time is not its line's time there.</source>
      <translation>VANT {k}: o tempo de um ponto de passagem não é o tempo da sua linha naquele ponto.</translation>
    </message>
    <message>
      <source>UAV {k}: a waypoint of its mission is not on the line it flies.</source>
      <translation>VANT {k}: um ponto de passagem da sua missão não está na linha que ele voa.</translation>
    </message>
    <message>
      <source>UAV {k}: length is {reported:.3f} m, its line measures {measured:.3f} m.</source>
      <translation>VANT {k}: o comprimento é {reported:.3f} m, mas a sua linha mede {measured:.3f} m.</translation>
    </message>
    <message>
      <source>UAV {k}: flight time is {reported:.3f} s, its line takes {measured:.3f} s.</source>
      <translation>VANT {k}: o tempo de voo é {reported:.3f} s, mas a sua linha leva {measured:.3f} s.</translation>
    </message>
    <message>
      <source>UAV {k} turns on a radius of {radius:.1f} m, tighter than its {limit:.1f} m.</source>
      <translation>O VANT {k} faz curvas com raio de {radius:.1f} m, mais fechadas que o seu limite de {limit:.1f} m.</translation>
    </message>
    <message>
      <source>UAV {k}: the times of its waypoints go backwards.</source>
      <translation>VANT {k}: os tempos dos seus pontos de passagem andam para trás.</translation>
    </message>
    <message>
      <source>UAV {k}: the row ends of its mission are not those of its plan.</source>
      <translation>VANT {k}: as extremidades de faixa da sua missão não são as do seu plano.</translation>
    </message>
    <message>
      <source>UAV {k}: row {row} is not flown straight from its lead-in to its lead-out.</source>
      <translation>VANT {k}: a faixa {row} não é voada em linha reta da sua entrada reta até a sua saída reta.</translation>
    </message>
    <message>
      <source>UAV {k}: a lead-in or lead-out of row {row} is not {lead:.1f} m long.</source>
      <translation>VANT {k}: uma entrada reta ou saída reta da faixa {row} não tem {lead:.1f} m de comprimento.</translation>
    </message>
    <message>
      <source>flight time</source>
      <translation>tempo de voo</translation>
    </message>
    <message>
      <source>landing time</source>
      <translation>horário de pouso</translation>
    </message>
    <message>
      <source>setup start</source>
      <translation>início da preparação</translation>
    </message>
    <message>
      <source>setup delay</source>
      <translation>atraso de preparação</translation>
    </message>
    <message>
      <source>take-offs</source>
      <translation>decolagens</translation>
    </message>
    <message>
      <source>landings</source>
      <translation>pousos</translation>
    </message>
    <message>
      <source>UAV {k}: {what} is {reported:.6f}, recomputed {expected:.6f}.</source>
      <translation>VANT {k}: {what} = {reported:.6f}, mas o valor recalculado é {expected:.6f}.</translation>
    </message>
    <message>
      <source>Launch orders are {orders}, not 1 … {count}.</source>
      <translation>As ordens de lançamento são {orders}, e não 1 … {count}.</translation>
    </message>
    <message>
      <source>UAV {k} holds {hold:.1f} s for a landing slot nobody asked for.</source>
      <translation>O VANT {k} fica em espera {hold:.1f} s por uma vaga de pouso que ninguém pediu.</translation>
    </message>
    <message>
      <source>UAV {k} flies {flight:.2f} min, its battery allows {battery:.2f} min (the reserve kept).</source>
      <translation>O VANT {k} voa {flight:.2f} min, mas a sua bateria permite {battery:.2f} min (mantida a reserva).</translation>
    </message>
    <message>
      <source>UAV {k}: operator is {operator}, expected {expected}.</source>
      <translation>VANT {k}: o operador é {operator}, mas era esperado {expected}.</translation>
    </message>
    <message>
      <source>UAV {k}: {count} waypoints cannot be base, row ends in pairs, base.</source>
      <translation>VANT {k}: {count} pontos de passagem não podem formar a sequência base, extremidades de faixa em pares, base.</translation>
    </message>
    <message>
      <source>UAV {k}: its row list does not match its waypoints.</source>
      <translation>VANT {k}: sua lista de faixas não corresponde aos seus pontos de passagem.</translation>
    </message>
    <message>
      <source>UAV {k}: waypoints {a} ({kind_a}, row {row_a}) and {b} ({kind_b}, row {row_b}) are not the two ends of one row.</source>
      <translation>VANT {k}: os pontos de passagem {a} ({kind_a}, faixa {row_a}) e {b} ({kind_b}, faixa {row_b}) não são as duas extremidades de uma mesma faixa.</translation>
    </message>
    <message>
      <source>UAVs {a} and {b} come {distance:.1f} m close at {minute:.2f} min, less than {separation:g} m within {step:g} m of height.</source>
      <translation>Os VANTs {a} e {b} chegam a {distance:.1f} m um do outro em {minute:.2f} min, menos que {separation:g} m com menos de {step:g} m de diferença de altura.</translation>
    </message>
    <message>
      <source>The mission time is {reported:.3f} s, recomputed {expected:.3f} s.</source>
      <translation>O tempo de missão é {reported:.3f} s, mas o valor recalculado é {expected:.3f} s.</translation>
    </message>
    <message>
      <source>The lower bound {lower:.3f} s is above the mission time {mission:.3f} s.</source>
      <translation>O limite inferior de {lower:.3f} s é maior que o tempo de missão de {mission:.3f} s.</translation>
    </message>
    <message>
      <source>UAV {k} flies sorties {sorties}, not 1 … {count}.</source>
      <translation>O VANT {k} voa as surtidas {sorties}, e não 1 … {count}.</translation>
    </message>
    <message>
      <source>{name} flies {times} routes; the fleet has it {count} time(s).</source>
      <translation>{name} voa {times} rotas, mas aparece {count} vez(es) na frota.</translation>
    </message>
    <message>
      <source>UAV {k}: waypoint {index} has ETA {eta:.3f} s, recomputed {expected:.3f} s.</source>
      <translation>VANT {k}: o ponto de passagem {index} tem ETA de {eta:.3f} s, mas o valor recalculado é {expected:.3f} s.</translation>
    </message>
    <message>
      <source>UAV {k} takes off at {launch:.1f} s, before it can (at {ready:.1f} s, eq. 26).</source>
      <translation>O VANT {k} decola em {launch:.1f} s, antes de poder (em {ready:.1f} s, eq. 26).</translation>
    </message>
    <message>
      <source>UAV {k}: the route does not start and end at the base.</source>
      <translation>VANT {k}: a rota não começa e termina na base.</translation>
    </message>
    <message>
      <source>UAV {k}: the waypoints of row {row} are not at that row's two ends.</source>
      <translation>VANT {k}: os pontos de passagem da faixa {row} não estão nas duas extremidades dessa faixa.</translation>
    </message>
    <message>
      <source>Two {what} are less than {interval:g} s apart.</source>
      <translation>Há {what} com menos de {interval:g} s de intervalo entre si.</translation>
    </message>
    <message>
      <source>Row {row} is flown {times} times instead of once.</source>
      <translation>A faixa {row} é percorrida {times} vezes em vez de uma só.</translation>
    </message>
    <message>
      <source>The landings could not be spaced {interval:g} s apart within {rounds} re-timings: lower LANDING_INTERVAL.</source>
      <translation>Não foi possível espaçar os pousos de {interval:g} s em {rounds} reajustes de horário: diminua LANDING_INTERVAL.</translation>
    </message>
    <message>
      <source>The UAVs could not be kept {distance:g} m apart within {rounds} re-timings: raise ALTITUDE_STEP, lower SEPARATION or fly fewer UAVs (MAX_UAVS).</source>
      <translation>Não foi possível manter os VANTs a {distance:g} m uns dos outros em {rounds} reprogramações de horários: aumente ALTITUDE_STEP, reduza SEPARATION ou voe com menos VANTs (MAX_UAVS).</translation>
    </message>
    <message>
      <source>UAV {k} would hold {hold:.0f} s for its landing slot and then fly {flight:.1f} min, past its battery less the reserve ({battery:.1f} min): lower LANDING_INTERVAL or BATTERY_RESERVE, raise MAX_FLIGHT_TIME, or fly more UAVs.</source>
      <translation>O VANT {k} ficaria em espera {hold:.0f} s pela sua vaga de pouso e então voaria {flight:.1f} min, além da sua bateria menos a reserva ({battery:.1f} min): reduza LANDING_INTERVAL ou BATTERY_RESERVE, aumente MAX_FLIGHT_TIME ou voe com mais VANTs.</translation>
    </message>
    <message>
      <source>Checking the mission</source>
      <translation>Verificando a missão</translation>
    </message>
    <message>
      <source>Building the plan</source>
      <translation>Montando o plano</translation>
    </message>
    <message>
      <source>There are no rows to fly: check the area (INPUT) and the camera settings.</source>
      <translation>Não há faixas a percorrer: verifique a área (INPUT) e as configurações da câmera.</translation>
    </message>
    <message>
      <source>Solving the routing problem</source>
      <translation>Resolvendo o problema de roteamento</translation>
    </message>
    <message>
      <source>Planning sorties and battery swaps</source>
      <translation>Planejando surtidas e trocas de bateria</translation>
    </message>
    <message>
      <source>Balancing the other UAVs' routes: the latest of them lands at {best:.2f} min</source>
      <translation>Equilibrando as rotas dos outros VANTs: o último deles pousa em {best:.2f} min</translation>
    </message>
    <message>
      <source>Best plan {best:.2f} min, proven bound {bound:.2f} min</source>
      <translation>Melhor plano: {best:.2f} min; limite comprovado: {bound:.2f} min</translation>
    </message>
    <message>
      <source>Solving the routing problem with one sortie per UAV</source>
      <translation>Resolvendo o problema de roteamento com uma surtida por VANT</translation>
    </message>
    <message>
      <source>No plan of sorties flies every row within the batteries: raise BATTERIES, MAX_UAVS or MAX_FLIGHT_TIME, add CHARGERS, or choose a BASE closer to the area.</source>
      <translation>Nenhum plano de surtidas voa todas as faixas dentro das baterias: aumente BATTERIES, MAX_UAVS ou MAX_FLIGHT_TIME, acrescente CHARGERS ou escolha uma BASE mais perto da área.</translation>
    </message>
    <message>
      <source>Unknown FORMULATION "{name}": choose strong or paper.</source>
      <translation>FORMULATION desconhecida "{name}": escolha strong ou paper.</translation>
    </message>
    <message>
      <source>Unknown BALANCING "{name}": choose iterative, none, weighted_count or weighted_mean.</source>
      <translation>BALANCING desconhecido "{name}": escolha iterative, none, weighted_count ou weighted_mean.</translation>
    </message>
    <message>
      <source>The rows need at least {need} min of flight in total, but the {batteries} charged batteries of the {fleet} UAVs allow {capacity} min together: raise BATTERIES (or the fleet table's batteries column), add CHARGERS, raise MAX_UAVS, or cover a smaller area.</source>
      <translation>As faixas precisam de pelo menos {need} min de voo no total, mas as {batteries} baterias carregadas dos {fleet} VANTs permitem {capacity} min juntas: aumente BATTERIES (ou a coluna batteries da tabela da frota), acrescente CHARGERS, aumente MAX_UAVS ou cubra uma área menor.</translation>
    </message>
    <message>
      <source>The rows need at least {need} min of flight in total, but the batteries of the {fleet} UAVs allow {capacity} min together: at least {uavs} UAVs would be needed, and MAX_UAVS is {fleet}. Raise MAX_UAVS or MAX_FLIGHT_TIME, give each UAV more BATTERIES to swap, or cover a smaller area.</source>
      <translation>As faixas precisam de pelo menos {need} min de voo no total, mas as baterias dos {fleet} VANTs permitem {capacity} min juntas: seriam necessários pelo menos {uavs} VANTs, e MAX_UAVS é {fleet}. Aumente MAX_UAVS ou MAX_FLIGHT_TIME, dê a cada VANT mais BATTERIES para trocar, ou cubra uma área menor.</translation>
    </message>
    <message>
      <source>Internal error: the plan failed its own check ({problems}). Please report this.</source>
      <translation>Erro interno: o plano não passou na sua própria verificação ({problems}). Por favor, relate este problema.</translation>
    </message>
    <message>
      <source>Row {row} needs {need} min of flight (base → row → base), the longest battery allows {battery} min. Raise MAX_FLIGHT_TIME, choose a BASE closer to the area, or a SWEEP_ANGLE that gives shorter rows.</source>
      <translation>A faixa {row} exige {need} min de voo (base → faixa → base), mas a maior autonomia da bateria permite {battery} min. Aumente MAX_FLIGHT_TIME, escolha uma BASE mais próxima da área ou um SWEEP_ANGLE que gere faixas mais curtas.</translation>
    </message>
    <message>
      <source>No plan flies every row within the batteries ({battery} min of flight at most): raise MAX_FLIGHT_TIME or MAX_UAVS, or choose a BASE closer to the area.</source>
      <translation>Nenhum plano percorre todas as faixas dentro da autonomia das baterias ({battery} min de voo, no máximo): aumente MAX_FLIGHT_TIME ou MAX_UAVS, ou escolha uma BASE mais próxima da área.</translation>
    </message>
    <message>
      <source>No plan was found within the time limit of {seconds:g} s; raise TIME_LIMIT.</source>
      <translation>Nenhum plano foi encontrado dentro do limite de tempo de {seconds:g} s; aumente TIME_LIMIT.</translation>
    </message>
    <message>
      <source>Solving the routing problem, round {round}</source>
      <translation>Resolvendo o problema de roteamento, rodada {round}</translation>
    </message>
    <message>
      <source>TIME_LIMIT must be more than 0 seconds.</source>
      <translation>TIME_LIMIT deve ser maior que 0 segundos.</translation>
    </message>
    <message>
      <source>MIP_GAP must be from 0 to less than 100 %.</source>
      <translation>MIP_GAP deve ser maior ou igual a 0 e menor que 100 %.</translation>
    </message>
    <message>
      <source>The HiGHS solver is not installed: install the Python package highspy (pip install highspy), or choose the cbc SOLVER.</source>
      <translation>O solver HiGHS não está instalado: instale o pacote Python highspy (pip install highspy) ou escolha o SOLVER cbc.</translation>
    </message>
    <message>
      <source>The CBC solver was not found: install your distribution's CBC (Debian and Ubuntu: apt install coinor-cbc) or PuLP's (pip install "pulp[cbc]" from PuLP 4 on; PuLP 3 bundles it), or choose the highs SOLVER.</source>
      <translation>O solucionador CBC não foi encontrado: instale o CBC da sua distribuição (Debian e Ubuntu: apt install coinor-cbc) ou o do PuLP (pip install "pulp[cbc]" a partir do PuLP 4; o PuLP 3 já o traz), ou escolha o SOLVER highs.</translation>
    </message>
    <message>
      <source>Unknown SOLVER "{name}": choose highs or cbc.</source>
      <translation>SOLVER desconhecido "{name}": escolha highs ou cbc.</translation>
    </message>
    <message>
      <source>The {solver} solver failed ({error}); try the other SOLVER.</source>
      <translation>O solver {solver} falhou ({error}); tente o outro SOLVER.</translation>
    </message>
    <message>
      <source>on the line planned</source>
      <translation>na linha planejada</translation>
    </message>
    <message>
      <source>between two waypoints of its mission</source>
      <translation>entre dois waypoints da sua missão</translation>
    </message>
    <message>
      <source>The DEM has no elevation under the flight of UAV {k} at minute {minute:.1f} (at {x:.0f}, {y:.0f} in the area's metric frame): give a DEM that covers the base, the area and the way between them.</source>
      <translation>O DEM não tem elevação sob o voo do VANT {k} no minuto {minute:.1f} (em {x:.0f}, {y:.0f} no referencial métrico da área): forneça um DEM que cubra a base, a área e o caminho entre elas.</translation>
    </message>
    <message>
      <source>UAV {k} would pass {above:.1f} m above the ground at minute {minute:.1f} (at {x:.0f}, {y:.0f} in the area's metric frame, {what}), less than MIN_CLEARANCE {clearance:g} m: raise ALTITUDE, choose TERRAIN_MODE row or follow, or a BASE with clear ground around it and on the way to the area.</source>
      <translation>O VANT {k} passaria a {above:.1f} m acima do solo no minuto {minute:.1f} (em {x:.0f}, {y:.0f} no referencial métrico da área, {what}), menos que MIN_CLEARANCE {clearance:g} m: aumente ALTITUDE, escolha TERRAIN_MODE row ou follow, ou uma BASE com terreno livre ao redor e no caminho até a área.</translation>
    </message>
    <message>
      <source>raise ALTITUDE, choose TERRAIN_MODE row or follow, or a BASE on higher ground</source>
      <translation>aumente ALTITUDE, escolha TERRAIN_MODE row ou follow, ou uma BASE em terreno mais alto</translation>
    </message>
    <message>
      <source>raise ALTITUDE</source>
      <translation>aumente ALTITUDE</translation>
    </message>
    <message>
      <source>raise ALTITUDE or choose TERRAIN_MODE row</source>
      <translation>aumente ALTITUDE ou escolha TERRAIN_MODE row</translation>
    </message>
    <message>
      <source>Flying ALTITUDE {altitude:g} m in TERRAIN_MODE {mode}, the UAV would come as low as {least:.1f} m above the ground under its footprint, less than MIN_CLEARANCE {clearance:g} m: {fixes}.</source>
      <translation>Voando a ALTITUDE {altitude:g} m em TERRAIN_MODE {mode}, o VANT chegaria a apenas {least:.1f} m acima do solo sob a sua área imageada, menos que MIN_CLEARANCE {clearance:g} m: {fixes}.</translation>
    </message>
    <message>
      <source>The ground across the rows is too rough to lay them out for one footprint in TERRAIN_MODE {mode}: raise ALTITUDE, or choose TERRAIN_MODE row.</source>
      <translation>O terreno através das faixas é acidentado demais para dispô-las com uma só largura imageada em TERRAIN_MODE {mode}: aumente ALTITUDE ou escolha TERRAIN_MODE row.</translation>
    </message>
    <message>
      <source>The DEM has no elevation under row {row} (at {x:.0f}, {y:.0f} in the area's metric frame): give a DEM that covers the whole area and its surroundings, with no holes (no-data cells) there.</source>
      <translation>O DEM não tem elevação sob a faixa {row} (em {x:.0f}, {y:.0f} no referencial métrico da área): forneça um DEM que cubra toda a área e seus arredores, sem buracos (células sem dados) ali.</translation>
    </message>
    <message>
      <source>Sampling the DEM every {spacing:g} m under the photos of these rows would take {count:.0f} million points: raise TERRAIN_SPACING to {least:.0f} m or more.</source>
      <translation>Amostrar o DEM a cada {spacing:g} m sob as fotos destas faixas exigiria {count:.0f} milhões de pontos: aumente TERRAIN_SPACING para {least:.0f} m ou mais.</translation>
    </message>
    <message>
      <source>install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu 24.04 and later: apt install python3-shapely), or build shapely on the system GEOS: python3 -m pip install --user --no-binary shapely "shapely&gt;=2,&lt;3" (needs the GEOS development files, e.g. libgeos-dev)</source>
      <translation>instale o shapely 2 da sua distribuição, onde houver (Debian 13 ou mais novo, Ubuntu 24.04 ou mais novo: apt install python3-shapely), ou compile o shapely sobre o GEOS do sistema: python3 -m pip install --user --no-binary shapely "shapely&gt;=2,&lt;3" (requer os arquivos de desenvolvimento do GEOS, por exemplo libgeos-dev)</translation>
    </message>
    <message>
      <source>install shapely from the OSGeo4W installer (package python3-shapely) and remove the shapely that pip or qpip installed</source>
      <translation>instale o shapely pelo instalador OSGeo4W (pacote python3-shapely) e remova o shapely que o pip ou o qpip instalou</translation>
    </message>
    <message>
      <source>remove the shapely that pip or qpip installed, so that QGIS uses the one its installer ships</source>
      <translation>remova o shapely que o pip ou o qpip instalou, para que o QGIS use o que vem com o seu instalador</translation>
    </message>
    <message>
      <source>This algorithm needs Python packages that QGIS cannot import: {reasons}. Install them with the qpip plugin (Plugins &gt; Manage and Install Plugins &gt; qpip, then restart QGIS), or in a terminal with the Python that runs QGIS: python3 -m pip install --user {specs}</source>
      <translation>Este algoritmo precisa de pacotes Python que o QGIS não consegue importar: {reasons}. Instale-os com o complemento qpip (Complementos &gt; Gerenciar e Instalar Complementos &gt; qpip; depois reinicie o QGIS) ou, em um terminal, com o Python que executa o QGIS: python3 -m pip install --user {specs}</translation>
    </message>
    <message>
      <source>shapely {shapely_version} ({location}) is built on GEOS {shapely_geos}, but QGIS runs on GEOS {qgis_geos}; two GEOS in one process corrupt geometries. To fix it, {fix}, then restart QGIS.</source>
      <translation>O shapely {shapely_version} ({location}) foi construído sobre o GEOS {shapely_geos}, mas o QGIS usa o GEOS {qgis_geos}; dois GEOS no mesmo processo corrompem geometrias. Para corrigir, {fix} e reinicie o QGIS.</translation>
    </message>
    <message>
      <source>install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu 24.04 and later: apt install python3-shapely), or the wheels that bundle GEOS {geos}: python3 -m pip install --user "{spec}"</source>
      <translation>instale o shapely 2 da sua distribuição, onde houver (Debian 13 ou mais novo, Ubuntu 24.04 ou mais novo: apt install python3-shapely), ou os pacotes wheel que trazem o GEOS {geos}: python3 -m pip install --user "{spec}"</translation>
    </message>
    <message>
      <source>{module} {version} is too old; {spec} is needed</source>
      <translation>{module} {version} é antigo demais; é necessário {spec}</translation>
    </message>
    <message>
      <source>{module} is not installed ({reason})</source>
      <translation>{module} não está instalado ({reason})</translation>
    </message>
    <message>
      <source>Compute coverage rows</source>
      <translation>Calcular faixas de cobertura</translation>
    </message>
    <message>
      <source>Lays out the parallel rows a camera UAV flies to photograph a whole area with the side overlap asked for, without planning the flights: how many rows, how far apart, how wide a strip each photo covers and, with the image width, the ground size of a pixel. Try altitudes, cameras and overlaps here before planning the mission.</source>
      <translation>Traça as faixas paralelas que um VANT com câmera percorre para fotografar uma área inteira com a sobreposição lateral pedida, sem planejar os voos: quantas faixas, a que distância uma da outra, a largura da faixa de terreno que cada foto cobre e, com a largura da imagem, o tamanho de um pixel no solo. Experimente aqui alturas, câmeras e sobreposições antes de planejar a missão.</translation>
    </message>
    <message>
      <source>Avellar et al. 2015, §3.1. The footprint across track is L = H·l/f (eq. 1): altitude H, sensor width l, focal length f. The area's width h_min across the rows (its minimum width, by rotating calipers, unless a row direction is given) takes N_l = ceil(h_min / (L·(1 − s))) rows (eq. 2), s the side overlap, spaced d_l = h_min / N_l (eq. 3), row i on the line y_i = i·d_l − d_l/2 (eq. 4). In exact mode each line is clipped to the area, so one line may carry several rows; convex hull mode covers the hull, as the paper does. Row i joins the graph nodes node_a = 2i and node_b = 2i + 1 (the base is node 1). With the sensor height h_s the photos along a row are H·h_s/f·(1 − front overlap) apart; the GSD is 100·H·l/(f·image width) cm, so a target GSD is flown at H = GSD·f·image width/l (eq. 25). Camera presets give l, f, h_s, the image size and the camera's minimum trigger interval.</source>
      <translation>Avellar et al. 2015, §3.1. A largura imageada transversal é L = H·l/f (eq. 1): altura H, largura do sensor l, distância focal f. A largura h_min da área transversal às faixas (sua largura mínima, por rotating calipers, a menos que se dê a direção das faixas) pede N_l = ceil(h_min / (L·(1 − s))) faixas (eq. 2), s a sobreposição lateral, espaçadas de d_l = h_min / N_l (eq. 3), a faixa i na linha y_i = i·d_l − d_l/2 (eq. 4). No modo exato cada linha é recortada pela área, e uma linha pode conter várias faixas; o modo envoltória convexa cobre a envoltória, como no artigo. A faixa i liga os nós do grafo node_a = 2i e node_b = 2i + 1 (a base é o nó 1). Com a altura do sensor h_s, as fotos ao longo de uma faixa ficam a H·h_s/f·(1 − sobreposição frontal) uma da outra; o GSD é 100·H·l/(f·largura da imagem) cm, então um GSD desejado é voado a H = GSD·f·largura da imagem/l (eq. 25). As predefinições de câmera dão l, f, h_s, o tamanho da imagem e o intervalo mínimo de disparo da câmera.</translation>
    </message>
    <message>
      <source>coverage</source>
      <translation>cobertura</translation>
    </message>
    <message>
      <source>rows</source>
      <translation>faixas</translation>
    </message>
    <message>
      <source>sweep</source>
      <translation>varredura</translation>
    </message>
    <message>
      <source>overlap</source>
      <translation>sobreposição</translation>
    </message>
    <message>
      <source>footprint</source>
      <translation>largura imageada</translation>
    </message>
    <message>
      <source>camera</source>
      <translation>câmera</translation>
    </message>
    <message>
      <source>agriculture</source>
      <translation>agricultura</translation>
    </message>
    <message>
      <source>Optional, with a DEM in TERRAIN_MODE flat: where the UAVs take off, since ALTITUDE is then measured from the ground there, and the rows are spaced for the highest ground under them. Not needed otherwise (the plan's own base is set in 'Plan multi-UAV coverage mission').</source>
      <translation>Opcional, com um DEM em TERRAIN_MODE flat: de onde os VANTs decolam, pois ALTITUDE é então medida a partir do solo ali, e as faixas são espaçadas para o terreno mais alto sob elas. Desnecessário nos outros casos (a base do plano é definida em 'Planejar missão de cobertura multi-VANT').</translation>
    </message>
    <message>
      <source>Where to save the rows: one line per row, in the layer's CRS, with its number, its two ends (node_a, node_b), the sweep line it lies on, its length in metres, the row spacing and the photo count. Load it over imagery to check the coverage before you fly.</source>
      <translation>Onde salvar as faixas: uma linha por faixa, no SRC da camada, com seu número, suas duas extremidades (node_a, node_b), a linha de varredura em que está, seu comprimento em metros, o espaçamento entre faixas e o número de fotos. Carregue-a sobre uma imagem para conferir a cobertura antes de voar.</translation>
    </message>
    <message>
      <source>Launch point (base)</source>
      <translation>Ponto de lançamento (base)</translation>
    </message>
    <message>
      <source>Coverage rows</source>
      <translation>Faixas de cobertura</translation>
    </message>
    <message>
      <source>Number of rows</source>
      <translation>Número de faixas</translation>
    </message>
    <message>
      <source>Row spacing (m)</source>
      <translation>Espaçamento entre faixas (m)</translation>
    </message>
    <message>
      <source>Row direction (degrees clockwise from north)</source>
      <translation>Direção das faixas (graus no sentido horário a partir do norte)</translation>
    </message>
    <message>
      <source>Area width across the rows (m)</source>
      <translation>Largura da área transversal às faixas (m)</translation>
    </message>
    <message>
      <source>{count} rows spaced {spacing:.2f} m, footprint {footprint:.2f} m, rows heading {heading:.1f}°.</source>
      <translation>{count} faixas espaçadas de {spacing:.2f} m, largura imageada de {footprint:.2f} m, faixas com rumo de {heading:.1f}°.</translation>
    </message>
    <message>
      <source>Export plan to KML (Google Earth)</source>
      <translation>Exportar plano para KML (Google Earth)</translation>
    </message>
    <message>
      <source>Writes a plan as KML, or KMZ when the file name ends in .kmz: one folder per UAV with its route at flight altitude (relative to the ground) and its numbered waypoints, in the UAV's colour, with launch, landing, flight time and battery use; the area outline and the base. Coordinates in WGS84 whatever the layers' CRS.</source>
      <translation>Grava um plano em KML, ou em KMZ quando o nome do arquivo termina em .kmz: uma pasta por VANT com sua rota na altura de voo (relativa ao solo) e seus pontos de passagem numerados, na cor do VANT, com lançamento, pouso, tempo de voo e uso da bateria; além do contorno da área e da base. Coordenadas em WGS84, qualquer que seja o SRC das camadas.</translation>
    </message>
    <message>
      <source>KML 2.2. Each UAV's folder holds its closed tour as a LineString — the line the plan flies, turns, lead-ins, take-off climb and landing approach included, from the routes layer's geometry with its heights (a layer without heights: straight between the waypoints) — and its waypoints as points: row starts and ends as circles, the end of the climb, lead-ins, lead-outs and the start of the approach as smaller diamonds, each with its ETA. Heights are above the launch point, with altitudeMode relativeToGround (Google Earth draws them above the terrain under each point, which matches the flight over flat ground). Colours are the palette of the layers' styles; launch, landing, flight time, battery use, vehicle and speed come from the routes' fields. The area (its largest polygon) and the base are drawn on the ground, outside the folders. A KMZ is the same document zipped as doc.kml.</source>
      <translation>KML 2.2. A pasta de cada VANT contém o seu circuito fechado como LineString — a linha que o plano voa, incluídas curvas, entradas retas, subida após a decolagem e aproximação para pouso, tirada da geometria da camada de rotas com as suas alturas (uma camada sem alturas: em linha reta entre os pontos de passagem) — e os seus pontos de passagem como pontos: inícios e fins de faixa como círculos, o fim da subida, as entradas retas, as saídas retas e o início da aproximação como losangos menores, cada um com a sua ETA. As alturas são acima do ponto de lançamento, com altitudeMode relativeToGround (o Google Earth as desenha acima do terreno sob cada ponto, o que corresponde ao voo sobre terreno plano). As cores são a paleta dos estilos das camadas; lançamento, pouso, tempo de voo, uso da bateria, veículo e velocidade vêm dos campos das rotas. A área (o seu maior polígono) e a base são desenhadas no solo, fora das pastas. Um KMZ é o mesmo documento compactado como doc.kml.</translation>
    </message>
    <message>
      <source>The routes layer a plan wrote (the UAV routes output of 'Plan multi-UAV coverage mission'), with its fields as written.</source>
      <translation>A camada de rotas gravada por um plano (a saída Rotas dos VANTs de 'Planejar missão de cobertura multi-VANT'), com os campos como foram gravados.</translation>
    </message>
    <message>
      <source>The waypoints layer of the same plan (its Waypoints output).</source>
      <translation>A camada de pontos de passagem do mesmo plano (sua saída Pontos de passagem).</translation>
    </message>
    <message>
      <source>export</source>
      <translation>exportação</translation>
    </message>
    <message>
      <source>UAV routes</source>
      <translation>Rotas dos VANTs</translation>
    </message>
    <message>
      <source>Waypoints</source>
      <translation>Pontos de passagem (waypoints)</translation>
    </message>
    <message>
      <source>Optional polygon layer drawn as the survey area's outline, to check the coverage in Google Earth.</source>
      <translation>Camada de polígonos opcional, desenhada como contorno da área do levantamento, para conferir a cobertura no Google Earth.</translation>
    </message>
    <message>
      <source>Draw a curtain from each route down to the ground, which makes flight heights easy to read in Google Earth. Typical: off (the default) for a clean view; on to check the clearance over terrain.</source>
      <translation>Desenha uma cortina de cada rota até o solo, o que facilita ler as alturas de voo no Google Earth. Típico: desligado (o padrão) para uma vista limpa; ligado para conferir a folga sobre o terreno.</translation>
    </message>
    <message>
      <source>Where to write the file: .kml, or .kmz for a zipped KML, smaller to send to the field.</source>
      <translation>Onde gravar o arquivo: .kml, ou .kmz para um KML compactado, menor para enviar ao campo.</translation>
    </message>
    <message>
      <source>Area outline</source>
      <translation>Contorno da área</translation>
    </message>
    <message>
      <source>Extrude routes to the ground</source>
      <translation>Estender as rotas até o solo</translation>
    </message>
    <message>
      <source>KML file</source>
      <translation>Arquivo KML</translation>
    </message>
    <message>
      <source>KML files (*.kml);;KMZ files (*.kmz)</source>
      <translation>Arquivos KML (*.kml);;Arquivos KMZ (*.kmz)</translation>
    </message>
    <message>
      <source>{count} UAV route(s) written to {path}.</source>
      <translation>{count} rota(s) de VANT gravada(s) em {path}.</translation>
    </message>
    <message>
      <source>Export plan to autopilot mission files</source>
      <translation>Exportar plano para arquivos de missão do piloto automático</translation>
    </message>
    <message>
      <source>Writes one mission per UAV for the ground station, flying the plan as planned: QGroundControl .plan and/or MAVLink .waypoints (QGC WPL 110, read by Mission Planner and QGroundControl), for ArduPilot or PX4: take-off, the planned speed, a waypoint at each lead-in, row end and lead-out, the camera triggering by distance along each row only, and a landing at the base (fixed-wing: along the planned approach). Files are named &lt;layer&gt;_uav&lt;k&gt;.plan / .waypoints, or &lt;layer&gt;_uav&lt;k&gt;_s&lt;n&gt;.plan per sortie n when UAVs fly several (one file per sortie, each from take-off to landing).</source>
      <translation>Grava uma missão por VANT para a estação de solo, voando o plano como foi planejado: .plan do QGroundControl e/ou .waypoints MAVLink (QGC WPL 110, lido pelo Mission Planner e pelo QGroundControl), para ArduPilot ou PX4: decolagem, a velocidade planejada, um ponto de passagem em cada entrada reta, extremidade de faixa e saída reta, o disparo da câmera por distância apenas ao longo de cada faixa, e um pouso na base (asa fixa: pela aproximação planejada). Os arquivos se chamam &lt;layer&gt;_uav&lt;k&gt;.plan / .waypoints, ou &lt;layer&gt;_uav&lt;k&gt;_s&lt;n&gt;.plan por voo n quando os VANTs fazem vários (um arquivo por voo, cada um da decolagem ao pouso).</translation>
    </message>
    <message>
      <source>Each UAV's mission is, in order: MAV_CMD_NAV_TAKEOFF (22) from the base to the flight altitude (ArduPilot fixed-wing: then a waypoint at the end of the planned climb; PX4 fixed-wing: the take-off item is at the end of the climb, which sets its course); MAV_CMD_DO_CHANGE_SPEED (178) to the plan's speed (fixed-wing airspeed, multirotor ground speed; no wind is modelled); for each row in flight order, MAV_CMD_NAV_WAYPOINT (16) at its lead-in when planned, a waypoint at its start, MAV_CMD_DO_SET_CAM_TRIGG_DIST (206) with the plan's photo spacing, a waypoint at its end, 206 with 0 (camera off), a waypoint at its lead-out when planned; then the landing: fixed-wing MAV_CMD_DO_LAND_START (189), a waypoint at the start of the planned approach, MAV_CMD_NAV_LAND (21) at the base; multirotor MAV_CMD_NAV_LAND at the base. This is the landing pattern QGroundControl itself writes; DO_LAND_START carries the approach position for PX4 and none for ArduPilot (4.2 and later), as QGroundControl does. Altitudes are relative to the launch point (MAV_FRAME_GLOBAL_RELATIVE_ALT). Rows are single waypoints, never a survey item, so the ground station does not lay out a grid of its own. The .plan names the autopilot (firmwareType 3 ArduPilot, 12 PX4) and the vehicle (vehicleType 1 fixed-wing, 2 multirotor) from the routes layer. Without a photo spacing the camera items are left out.</source>
      <translation>A missão de cada VANT é, em ordem: MAV_CMD_NAV_TAKEOFF (22) da base até a altura de voo (ArduPilot asa fixa: depois um ponto de passagem no fim da subida planejada; PX4 asa fixa: o item de decolagem fica no fim da subida, o que define o seu rumo); MAV_CMD_DO_CHANGE_SPEED (178) para a velocidade do plano (velocidade em relação ao ar na asa fixa, velocidade em relação ao solo no multirrotor; nenhum vento é modelado); para cada faixa na ordem de voo, MAV_CMD_NAV_WAYPOINT (16) na sua entrada reta, quando planejada, um ponto de passagem no seu início, MAV_CMD_DO_SET_CAM_TRIGG_DIST (206) com o espaçamento entre fotos do plano, um ponto de passagem no seu fim, 206 com 0 (câmera desligada), um ponto de passagem na sua saída reta, quando planejada; depois o pouso: asa fixa MAV_CMD_DO_LAND_START (189), um ponto de passagem no início da aproximação planejada, MAV_CMD_NAV_LAND (21) na base; multirrotor MAV_CMD_NAV_LAND na base. Este é o padrão de pouso que o próprio QGroundControl grava; DO_LAND_START leva a posição da aproximação para o PX4 e nenhuma para o ArduPilot (4.2 ou mais novo), como faz o QGroundControl. As alturas são relativas ao ponto de lançamento (MAV_FRAME_GLOBAL_RELATIVE_ALT). As faixas são pontos de passagem simples, nunca um item de levantamento (survey), para que a estação de solo não monte uma grade própria. O .plan indica o piloto automático (firmwareType 3 ArduPilot, 12 PX4) e o veículo (vehicleType 1 asa fixa, 2 multirrotor) a partir da camada de rotas. Sem espaçamento entre fotos, os itens de câmera ficam de fora.</translation>
    </message>
    <message>
      <source>waypoints</source>
      <translation>pontos de passagem</translation>
    </message>
    <message>
      <source>autopilot</source>
      <translation>piloto automático</translation>
    </message>
    <message>
      <source>Which files to write for each UAV: a QGroundControl .plan, a MAVLink .waypoints file (QGC WPL 110, read by Mission Planner and QGroundControl), or both (the default).</source>
      <translation>Quais arquivos gravar para cada VANT: um .plan do QGroundControl, um arquivo .waypoints MAVLink (QGC WPL 110, lido pelo Mission Planner e pelo QGroundControl) ou ambos (o padrão).</translation>
    </message>
    <message>
      <source>The flight controller that will fly the missions. It decides how the take-off and the landing are written: ArduPilot takes off on the heading it is launched on, so launch a fixed-wing towards the end of the planned climb (the first waypoint); PX4 climbs along the line from the launch to its take-off item, placed at the end of the planned climb. Both land a fixed-wing along the planned approach, into the landing heading of the plan. Default: ArduPilot.</source>
      <translation>A controladora de voo que vai voar as missões. Ela decide como a decolagem e o pouso são gravados: o ArduPilot decola no rumo em que é lançado, então lance uma asa fixa na direção do fim da subida planejada (o primeiro ponto de passagem); o PX4 sobe ao longo da linha que vai do lançamento até o seu item de decolagem, colocado no fim da subida planejada. Ambos pousam uma asa fixa pela aproximação planejada, no rumo de pouso do plano. Padrão: ArduPilot.</translation>
    </message>
    <message>
      <source>Folder for the mission files, one per UAV and format, named after the routes layer (created when missing); files of the same name there are replaced.</source>
      <translation>Pasta dos arquivos de missão, um por VANT e formato, com o nome da camada de rotas (criada se não existir); arquivos de mesmo nome nela são substituídos.</translation>
    </message>
    <message>
      <source>File format</source>
      <translation>Formato dos arquivos</translation>
    </message>
    <message>
      <source>Autopilot</source>
      <translation>Piloto automático</translation>
    </message>
    <message>
      <source>Output folder</source>
      <translation>Pasta de saída</translation>
    </message>
    <message>
      <source>Files written</source>
      <translation>Arquivos gravados</translation>
    </message>
    <message>
      <source>The routes carry no photo trigger distance (plan with the sensor height to get one): the files have no camera commands.</source>
      <translation>As rotas não trazem distância de disparo da câmera (planeje informando a altura do sensor para obtê-la): os arquivos não terão comandos de câmera.</translation>
    </message>
    <message>
      <source>QGroundControl plan (.plan)</source>
      <translation>Plano do QGroundControl (.plan)</translation>
    </message>
    <message>
      <source>MAVLink waypoints (.waypoints)</source>
      <translation>Pontos de passagem MAVLink (.waypoints)</translation>
    </message>
    <message>
      <source>Both</source>
      <translation>Ambos</translation>
    </message>
    <message>
      <source>ArduPilot (ArduPlane, ArduCopter)</source>
      <translation>ArduPilot (ArduPlane, ArduCopter)</translation>
    </message>
    <message>
      <source>PX4</source>
      <translation>PX4</translation>
    </message>
    <message>
      <source>UAV {k} glides down to land at {slope:.1f}°, steeper than PX4's default FW_LND_ANG of {limit:g}°: PX4 refuses such a mission on upload. Plan with a lower DESCENT_RATE or raise FW_LND_ANG.</source>
      <translation>O VANT {k} desce para pousar a {slope:.1f}°, mais inclinado que o FW_LND_ANG padrão do PX4, de {limit:g}°: o PX4 recusa essa missão no envio. Planeje com uma DESCENT_RATE menor ou aumente o FW_LND_ANG.</translation>
    </message>
    <message>
      <source>Plan multi-UAV coverage mission</source>
      <translation>Planejar missão de cobertura multi-VANT</translation>
    </message>
    <message>
      <source>Plans a minimum-time coverage mission for a team of camera UAVs: lays out the rows the camera needs, then decides how many UAVs to launch and which rows each flies, in which order and direction, so that the last UAV lands as early as possible, counting that each operator prepares one UAV at a time and that no flight outlasts its battery (less its reserve). Every time counts how the aircraft flies: a fixed wing's turns and lead-ins, a multirotor's stops, the take-off climb and the landing (FLIGHT_MODEL Paper times straight lines, as the paper). Writes the routes, the waypoints with their times from mission start, the rows with the UAV that flies them and, optionally, the crew's schedule and a KML for Google Earth; 'Export plan to autopilot mission files' turns the routes into missions for the ground station. With BATTERIES above 1 (or field CHARGERS) a UAV may land, have its battery swapped and fly again: the plan then chooses the sorties, who swaps when and the launch order too.</source>
      <translation>Planeja uma missão de cobertura de tempo mínimo para uma equipe de VANTs com câmera: traça as faixas de que a câmera precisa e depois decide quantos VANTs lançar e quais faixas cada um percorre, em que ordem e direção, para que o último VANT pouse o mais cedo possível, levando em conta que cada operador prepara um VANT por vez e que nenhum voo excede a sua bateria (menos a sua reserva). Todo tempo considera como a aeronave voa: as curvas e entradas retas de uma asa fixa, as paradas de um multirrotor, a subida após a decolagem e o pouso (o FLIGHT_MODEL Artigo cronometra linhas retas, como o artigo). Grava as rotas, os pontos de passagem com os seus tempos desde o início da missão, as faixas com o VANT que as percorre e, opcionalmente, o cronograma da equipe e um KML para o Google Earth; 'Exportar plano para arquivos de missão do piloto automático' transforma as rotas em missões para a estação de solo. Com BATTERIES acima de 1 (ou CHARGERS no campo) um VANT pode pousar, ter sua bateria trocada e voar de novo: o plano escolhe então os voos, quem troca quando e também a ordem de lançamento.</translation>
    </message>
    <message>
      <source>Avellar et al. 2015. The rows are those of 'Compute coverage rows' (eqs. 1–4); the routing MILP of eqs. 5–16 runs on a graph whose node 1 is the base and whose row i joins nodes 2i and 2i + 1. It minimises the mission time, the latest landing max_k T_k (eqs. 5–6), over the M UAVs available; UAV k takes off after the cumulative setup d_k = t_s·ceil(k/O) (eq. 7), t_s the setup time and O the operators; its flight stays within its battery L_k (eq. 8); each row is flown whole, by one UAV (eqs. 9–12); AVOID_DIAGONALS adds constraints 13–14, and the optimiser chooses how many UAVs fly (eqs. 15–16). Balancing Iterative is the paper's second strategy (§3.2): fix the longest route, remove its UAV and rows, solve again for the rest; Weighted, its first, adds ρ·m or ρ·mean(T_k) to the objective. FORMULATION Strong starts from a constructive plan improved by local search and a lower bound from the setup and work structure, lists every set of rows a UAV could fly in a better plan, each with its quickest (Held–Karp) tour, and picks one set per UAV by set partitioning, which proves the optimum; when the sets are too many it raises the bound with a linear relaxation over tours (column generation, each tour priced by a dynamic programme over rows and directions), branches on that relaxation up to 40 rows (eq. 52), re-solves the latest UAV's rows with its neighbours' and solves a model in which each row is one cluster with a direction choice, or searches on. It plans for the landing slots (the k-th UAV launched lands by the mission time less (k − 1)·LANDING_INTERVAL, eq. 53) and its bound counts them for any landing order (eqs. 55, 57); conflict delays, and the landings of several sorties, come after the routing, so the gap then includes what they cost. Paper solves eqs. 5–16 as published. Several sorties per UAV (issue 17, eqs. 29–39, 50–51 in the README): each sortie a tour within the battery (eq. 29), a setup before a UAV's first and a swap of SWAP_TIME before each later one, one task at a time per operator (eqs. 30–32), batteries and chargers (eqs. 33–34), the last landing minimised (eq. 35); solved by cutting the rows into sorties strip after strip, local search and ruin-and-recreate over sorties and the crew's task list, with a lower bound from the work, the operators and the rows' indivisibility (eqs. 36–39) and from an LP covering the rows by sorties (eqs. 50–51), and an exact search for jobs of up to 12 rows. Every plan is checked by an independent validator before anything is written.</source>
      <translation>Avellar et al. 2015. As faixas são as de 'Calcular faixas de cobertura' (eqs. 1–4); o MILP de roteamento das eqs. 5–16 é resolvido num grafo cujo nó 1 é a base e cuja faixa i liga os nós 2i e 2i + 1. Ele minimiza o tempo de missão, o último pouso max_k T_k (eqs. 5–6), sobre os M VANTs disponíveis; o VANT k decola após a preparação acumulada d_k = t_s·ceil(k/O) (eq. 7), t_s o tempo de preparação e O os operadores; seu voo cabe na bateria L_k (eq. 8); cada faixa é percorrida inteira, por um só VANT (eqs. 9–12); AVOID_DIAGONALS acrescenta as restrições 13–14, e o otimizador escolhe quantos VANTs voam (eqs. 15–16). O balanceamento Iterativo é a segunda estratégia do artigo (§3.2): fixa a rota mais longa, retira seu VANT e suas faixas e resolve de novo para o restante; o Ponderado, a primeira, soma ρ·m ou ρ·mean(T_k) ao objetivo. A FORMULATION Forte parte de um plano construtivo melhorado por busca local e de um limite inferior tirado da estrutura de preparação e trabalho, lista todo conjunto de faixas que um VANT poderia percorrer num plano melhor, cada um com seu circuito mais rápido (Held–Karp), e escolhe um conjunto por VANT por particionamento em conjuntos, o que prova o ótimo; quando os conjuntos são demais, eleva o limite com uma relaxação linear sobre circuitos (geração de colunas, cada circuito precificado por uma programação dinâmica sobre faixas e direções), ramifica sobre essa relaxação até 40 faixas (eq. 52), resolve de novo as faixas do último VANT junto com as dos vizinhos e resolve um modelo em que cada faixa é um agrupamento com escolha de direção, ou segue buscando. Ele planeja os horários de pouso (o k-ésimo VANT lançado pousa até o tempo de missão menos (k − 1)·LANDING_INTERVAL, eq. 53) e seu limite os conta para qualquer ordem de pouso (eqs. 55, 57); os atrasos por conflito, e os pousos de vários voos, vêm depois do roteamento, e a lacuna então inclui o que custam. Artigo resolve as eqs. 5–16 como publicadas. Vários voos por VANT (issue 17, eqs. 29–39 e 50–51 no README): cada voo um circuito dentro da bateria (eq. 29), uma preparação antes do primeiro voo de um VANT e uma troca de SWAP_TIME antes de cada um dos seguintes, uma tarefa por vez por operador (eqs. 30–32), baterias e carregadores (eqs. 33–34), o último pouso minimizado (eq. 35); resolvido cortando as faixas em voos faixa a faixa, com busca local e destruição e reconstrução sobre os voos e a lista de tarefas da equipe, com um limite inferior do trabalho, dos operadores e da indivisibilidade das faixas (eqs. 36–39) e de um LP que cobre as faixas com voos (eqs. 50–51), e uma busca exata para trabalhos de até 12 faixas. Todo plano é conferido por um validador independente antes de qualquer gravação.</translation>
    </message>
    <message>
      <source>routing</source>
      <translation>roteamento</translation>
    </message>
    <message>
      <source>multi-UAV</source>
      <translation>multi-VANT</translation>
    </message>
    <message>
      <source>fleet</source>
      <translation>frota</translation>
    </message>
    <message>
      <source>schedule</source>
      <translation>cronograma</translation>
    </message>
    <message>
      <source>optimisation</source>
      <translation>otimização</translation>
    </message>
    <message>
      <source>search and rescue</source>
      <translation>busca e salvamento</translation>
    </message>
    <message>
      <source>Where the UAVs take off and land: click it on the map or type 'x,y [EPSG:code]'. Put it where the crew really stands: every flight starts and ends there, so the way to the area and back counts in the mission time and the battery.</source>
      <translation>Onde os VANTs decolam e pousam: clique no mapa ou digite 'x,y [EPSG:código]'. Coloque-o onde a equipe de fato fica: todo voo começa e termina ali, então a ida até a área e a volta contam no tempo de missão e na bateria.</translation>
    </message>
    <message>
      <source>Where to save the routes: one 3-D line per sortie (per launched UAV when each flies once), the path it flies from take-off to landing (climb, turns, lead-ins, rows, approach; heights above the base, or above sea level with a DEM), with its UAV's launch order, the sortie, name, setup, take-off, flight and landing minutes from mission start, length in metres, rows, battery use (percent of the full endurance), vehicle type, speed, turn radius and reserve.</source>
      <translation>Onde salvar as rotas: uma linha 3-D por voo (por VANT lançado quando cada um voa uma vez), o caminho que ele voa da decolagem ao pouso (subida, curvas, entradas retas, faixas, aproximação; alturas acima da base, ou acima do nível do mar com um DEM), com a ordem de lançamento do seu VANT, o voo, nome, minutos de preparação, decolagem, voo e pouso desde o início da missão, comprimento em metros, faixas, uso da bateria (porcentagem da autonomia total), tipo de veículo, velocidade, raio de curva e reserva.</translation>
    </message>
    <message>
      <source>Where to save the waypoints of each sortie's mission, in flight order: UAV, sortie, sequence (from 1 in each sortie), kind (base; climb, end of a fixed wing's take-off climb; lead_in, start of the straight run before a row; row_start, camera on; terrain, along a terrain-following row; row_end, camera off; lead_out, end of the run after it; approach, start of a fixed wing's landing descent), row, height above the base in metres (the points' Z: above sea level with a DEM) and minutes from mission start.</source>
      <translation>Onde salvar os waypoints da missão de cada voo, na ordem de voo: VANT, voo, sequência (a partir de 1 em cada voo), tipo (base; climb, fim da subida de decolagem de uma asa fixa; lead_in, início da entrada reta antes de uma faixa; row_start, câmera ligada; terrain, ao longo de uma faixa que segue o terreno; row_end, câmera desligada; lead_out, fim da saída reta depois dela; approach, início da descida de pouso de uma asa fixa), faixa, altura acima da base em metros (o Z dos pontos: acima do nível do mar com um DEM) e minutos desde o início da missão.</translation>
    </message>
    <message>
      <source>Where to save the rows with the UAV and the sortie that fly each, its place in that sortie and the direction flown (forward: from node_a to node_b).</source>
      <translation>Onde salvar as faixas com o VANT e o voo que percorrem cada uma, sua posição nesse voo e a direção de voo (forward: de node_a para node_b).</translation>
    </message>
    <message>
      <source>Optional table for the crew, one row per task in time order: start and end (minutes from mission start), the task (setup, swap, charge, takeoff, landing), the operator who does it (setups and swaps; empty otherwise), the UAV by launch order and name, the sortie, the battery it flies and, for a charge, the charger.</source>
      <translation>Tabela opcional para a equipe, uma linha por tarefa em ordem de tempo: início e fim (minutos desde o início da missão), a tarefa (setup, swap, charge, takeoff, landing: preparação, troca, carga, decolagem, pouso), o operador que a faz (preparações e trocas; vazio nas demais), o VANT pela ordem de lançamento e pelo nome, o voo, a bateria que ele usa e, numa carga, o carregador.</translation>
    </message>
    <message>
      <source>Optional: where two UAVs of the plan come closer than SEPARATION while less than ALTITUDE_STEP apart in height, one point per conflict (midway between them at their closest), with the two UAVs, from when to when (minutes from mission start), their distance and heights. Empty when the plan is safe.</source>
      <translation>Opcional: onde dois VANTs do plano chegam mais perto que SEPARATION estando a menos de ALTITUDE_STEP de diferença de altura, um ponto por conflito (a meio caminho entre eles no momento de maior aproximação), com os dois VANTs, de quando a quando (minutos desde o início da missão), a sua distância e alturas. Vazia quando o plano é seguro.</translation>
    </message>
    <message>
      <source>Optional: also write the plan for Google Earth, as KML, or KMZ when the name ends in .kmz, as 'Export plan to KML (Google Earth)' does.</source>
      <translation>Opcional: grava também o plano para o Google Earth, em KML, ou em KMZ quando o nome termina em .kmz, como faz 'Exportar plano para KML (Google Earth)'.</translation>
    </message>
    <message>
      <source>Laying out the coverage rows (eqs. 1–4)…</source>
      <translation>Traçando as faixas de cobertura (eqs. 1–4)…</translation>
    </message>
    <message>
      <source>Planned rows</source>
      <translation>Faixas planejadas</translation>
    </message>
    <message>
      <source>Crew schedule</source>
      <translation>Cronograma da equipe</translation>
    </message>
    <message>
      <source>Conflicts</source>
      <translation>Conflitos</translation>
    </message>
    <message>
      <source>KML for Google Earth</source>
      <translation>KML para o Google Earth</translation>
    </message>
    <message>
      <source>Mission time (min)</source>
      <translation>Tempo de missão (min)</translation>
    </message>
    <message>
      <source>UAVs launched</source>
      <translation>VANTs lançados</translation>
    </message>
    <message>
      <source>Solver status</source>
      <translation>Status do solver</translation>
    </message>
    <message>
      <source>Optimality gap (%)</source>
      <translation>Gap de otimalidade (%)</translation>
    </message>
    <message>
      <source>Proven lower bound on the mission time (min)</source>
      <translation>Limite inferior provado do tempo de missão (min)</translation>
    </message>
    <message>
      <source>Least distance between two UAVs in one altitude band (m)</source>
      <translation>Menor distância entre dois VANTs num mesmo nível de altitude (m)</translation>
    </message>
    <message>
      <source>Flight model: the paper's (straight lines between row ends at one speed; no turns, lead-ins, climb, landing or battery reserve).</source>
      <translation>Modelo de voo: o do artigo (linhas retas entre extremidades de faixa a uma só velocidade; sem curvas, entradas retas, subida, pouso nem reserva de bateria).</translation>
    </message>
    <message>
      <source>{rows} rows; solving the routing problem for up to {uavs} UAVs…</source>
      <translation>{rows} faixas; resolvendo o problema de roteamento para até {uavs} VANTs…</translation>
    </message>
    <message>
      <source>SOLVER: {solver} is not available here; choose CBC, or install highspy for HiGHS.</source>
      <translation>SOLVER: {solver} não está disponível aqui; escolha CBC ou instale o highspy para usar o HiGHS.</translation>
    </message>
    <message>
      <source>{label} (BASE) cannot be placed in the area's metric frame (it lands at {xy}): give a launch point near the area, in the right CRS.</source>
      <translation>{label} (BASE) não pode ser posicionado no sistema métrico da área (ele cai em {xy}): informe um ponto de lançamento perto da área, no SRC correto.</translation>
    </message>
    <message>
      <source>Flight model: {vehicle} at {speed:g} m/s, turn radius {radius:.0f} m, lead-in {lead:.0f} m, climb {climb:g} m/s, descent {descent:g} m/s, battery reserve {reserve:.0f} %.</source>
      <translation>Modelo de voo: {vehicle} a {speed:g} m/s, raio de curva de {radius:.0f} m, entrada reta de {lead:.0f} m, subida a {climb:g} m/s, descida a {descent:g} m/s, reserva de bateria de {reserve:.0f} %.</translation>
    </message>
    <message>
      <source>FLIGHT_MODEL is Paper, so {names} have no effect.</source>
      <translation>FLIGHT_MODEL é Artigo, então {names} não têm efeito.</translation>
    </message>
    <message>
      <source>Mission planning</source>
      <translation>Planejamento de missão</translation>
    </message>
    <message>
      <source>Export</source>
      <translation>Exportação</translation>
    </message>
    <message>
      <source>drone</source>
      <translation>drone</translation>
    </message>
    <message>
      <source>UAV</source>
      <translation>VANT</translation>
    </message>
    <message>
      <source>survey</source>
      <translation>levantamento</translation>
    </message>
    <message>
      <source>photogrammetry</source>
      <translation>fotogrametria</translation>
    </message>
    <message>
      <source>flight plan</source>
      <translation>plano de voo</translation>
    </message>
    <message>
      <source>aerial mapping</source>
      <translation>mapeamento aéreo</translation>
    </message>
    <message>
      <source>{label} ({name}) must be a number; it is "{value}". Type digits, with a point for decimals.</source>
      <translation>{label} ({name}) deve ser um número; o valor é "{value}". Digite algarismos, com ponto para as casas decimais.</translation>
    </message>
    <message>
      <source>{label} ({name}) must be at least {limit:g}; it is {value:g}.</source>
      <translation>{label} ({name}) deve ser pelo menos {limit:g}; o valor é {value:g}.</translation>
    </message>
    <message>
      <source>{label} ({name}) must be at most {limit:g}; it is {value:g}.</source>
      <translation>{label} ({name}) deve ser no máximo {limit:g}; o valor é {value:g}.</translation>
    </message>
    <message>
      <source>{first_label} ({first}) and {second_label} ({second}) are both set to {path}; one would overwrite the other. Give each output its own file name.</source>
      <translation>{first_label} ({first}) e {second_label} ({second}) apontam ambos para {path}; um sobrescreveria o outro. Dê a cada saída um nome de arquivo próprio.</translation>
    </message>
    <message>
      <source>Canceled by user.</source>
      <translation>Cancelado pelo usuário.</translation>
    </message>
    <message>
      <source>Method</source>
      <translation>Método</translation>
    </message>
    <message>
      <source>Optional: the parts of the area outside every row's photo strip (the footprint width across each row, from its start to its end), so you can see before the flight what no photo will show. Empty when the rows cover the whole area.</source>
      <translation>Opcional: as partes da área fora da faixa de terreno fotografada de todas as faixas (a largura imageada transversal a cada faixa, do seu início ao seu fim), para que você veja antes do voo o que nenhuma foto vai mostrar. Vazia quando as faixas cobrem a área inteira.</translation>
    </message>
    <message>
      <source>Uncovered parts</source>
      <translation>Partes descobertas</translation>
    </message>
    <message>
      <source>Area covered by the photo strips (%)</source>
      <translation>Área coberta pelas faixas fotografadas (%)</translation>
    </message>
    <message>
      <source>The photo strips cover {covered:.2f} % of the area.</source>
      <translation>As faixas fotografadas cobrem {covered:.2f} % da área.</translation>
    </message>
    <message>
      <source>{text} {left:.2f} % is left out (OUTPUT_UNCOVERED shows where): raise SIDE_OVERLAP, or choose another SWEEP_ANGLE or AREA_MODE.</source>
      <translation>{text} {left:.2f} % fica de fora (OUTPUT_UNCOVERED mostra onde): aumente SIDE_OVERLAP, ou escolha outro SWEEP_ANGLE ou AREA_MODE.</translation>
    </message>
    <message>
      <source>a whole number</source>
      <translation>um número inteiro</translation>
    </message>
    <message>
      <source>a finite number</source>
      <translation>um número finito</translation>
    </message>
    <message>
      <source>a line layer (the UAV routes output of 'Plan multi-UAV coverage mission')</source>
      <translation>uma camada de linhas (a saída Rotas dos VANTs de 'Planejar missão de cobertura multi-VANT')</translation>
    </message>
    <message>
      <source>a point layer (the Waypoints output of 'Plan multi-UAV coverage mission')</source>
      <translation>uma camada de pontos (a saída Pontos de passagem (waypoints) de 'Planejar missão de cobertura multi-VANT')</translation>
    </message>
    <message>
      <source>a polygon layer (the area that was planned), or nothing</source>
      <translation>uma camada de polígonos (a área que foi planejada), ou nada</translation>
    </message>
    <message>
      <source>text</source>
      <translation>texto</translation>
    </message>
    <message>
      <source>fixed_wing or multirotor</source>
      <translation>fixed_wing ou multirotor</translation>
    </message>
    <message>
      <source>a speed of more than 0 m/s</source>
      <translation>uma velocidade maior que 0 m/s</translation>
    </message>
    <message>
      <source>ROUTES has no route: plan a mission first.</source>
      <translation>ROUTES não tem nenhuma rota: planeje uma missão primeiro.</translation>
    </message>
    <message>
      <source>{parameter} is a {kind} layer ({layer}): give {expected}.</source>
      <translation>{parameter} é uma camada do tipo {kind} ({layer}): informe {expected}.</translation>
    </message>
    <message>
      <source>{parameter} feature {fid}: field '{field}' is {value}, not {what}. Give the layer 'Plan multi-UAV coverage mission' wrote, with its fields as written.</source>
      <translation>{parameter}, feição {fid}: o campo '{field}' é {value}, não {what}. Informe a camada gravada por 'Planejar missão de cobertura multi-VANT', com os campos como foram gravados.</translation>
    </message>
    <message>
      <source>{parameter}: the layer could not be opened.</source>
      <translation>{parameter}: não foi possível abrir a camada.</translation>
    </message>
    <message>
      <source>{parameter} lacks the field(s) {fields}: give the layer that 'Plan multi-UAV coverage mission' wrote.</source>
      <translation>Falta(m) em {parameter} o(s) campo(s) {fields}: informe a camada gravada por 'Planejar missão de cobertura multi-VANT'.</translation>
    </message>
    <message>
      <source>WAYPOINTS feature {fid} has no geometry: give the waypoints layer 'Plan multi-UAV coverage mission' wrote, one point per waypoint.</source>
      <translation>A feição {fid} de WAYPOINTS não tem geometria: informe a camada de waypoints gravada por 'Planejar missão de cobertura multi-VANT', com um ponto por waypoint.</translation>
    </message>
    <message>
      <source>WAYPOINTS has no waypoint of UAV {k}, sortie {s}: give the waypoints of the same plan as ROUTES.</source>
      <translation>WAYPOINTS não tem ponto de passagem do VANT {k}, voo {s}: informe os pontos de passagem do mesmo plano de ROUTES.</translation>
    </message>
    <message>
      <source>WAYPOINTS feature {fid} holds {count} points: each waypoint is one point. Give the waypoints layer 'Plan multi-UAV coverage mission' wrote.</source>
      <translation>A feição {fid} de WAYPOINTS contém {count} pontos: cada waypoint é um único ponto. Informe a camada de waypoints gravada por 'Planejar missão de cobertura multi-VANT'.</translation>
    </message>
    <message>
      <source>ROUTES feature {fid}: the route line has a point without a valid position or height.</source>
      <translation>Feição {fid} de ROUTES: a linha da rota tem um ponto sem posição ou altura válida.</translation>
    </message>
    <message>
      <source>How many UAVs you have ready for this mission. The plan decides how many of them to launch: with few operators, launching more can make the mission longer, because each extra UAV waits for its setup. Typical: 2–4 (the default is 4).</source>
      <translation>Quantos VANTs você tem prontos para esta missão. O plano decide quantos deles lançar: com poucos operadores, lançar mais pode alongar a missão, porque cada VANT a mais espera a sua preparação. Típico: 2–4 (o padrão é 4).</translation>
    </message>
    <message>
      <source>How many people prepare and launch UAVs at the same time, each one UAV at a time. With one operator the UAVs take off one setup time apart; with two, two at a time. Typical: 1–2 (the default is 1).</source>
      <translation>Quantas pessoas preparam e lançam VANTs ao mesmo tempo, cada uma um VANT por vez. Com um operador, os VANTs decolam com um tempo de preparação de intervalo; com dois, de dois em dois. Típico: 1–2 (o padrão é 1).</translation>
    </message>
    <message>
      <source>Minutes one operator needs to get one UAV into the air: battery, pre-flight checks, GPS fix, launch. Typical: 3–10 min (the default is 4 min).</source>
      <translation>Minutos de que um operador precisa para pôr um VANT no ar: bateria, verificações pré-voo, sinal de GPS, lançamento. Típico: 3–10 min (o padrão é 4 min).</translation>
    </message>
    <message>
      <source>Minutes of flight one full battery gives, from take-off to landing; time on the ground is not counted. BATTERY_RESERVE is kept back from it: no route is planned longer than the rest. Typical: 20–30 min for a multirotor (the default is 30 min), 45–90 min for a fixed wing.</source>
      <translation>Minutos de voo que uma bateria cheia proporciona, da decolagem ao pouso; o tempo em solo não é contado. BATTERY_RESERVE é descontada deles: nenhuma rota é planejada mais longa que o restante. Típico: 20–30 min para um multirrotor (o padrão é 30 min), 45–90 min para uma asa fixa.</translation>
    </message>
    <message>
      <source>Ground speed of every UAV along the rows and between them, in metres per second; keep it slow enough for sharp photos at your shutter speed. Typical: 5–12 m/s for a multirotor, 15–20 m/s for a small fixed wing (the default is 15 m/s).</source>
      <translation>Velocidade em relação ao solo de todos os VANTs nas faixas e entre elas, em metros por segundo; mantenha-a baixa o bastante para fotos nítidas com a sua velocidade do obturador. Típico: 5–12 m/s para um multirrotor, 15–20 m/s para uma asa fixa pequena (o padrão é 15 m/s).</translation>
    </message>
    <message>
      <source>Optional table for a mixed fleet, one row per UAV, with columns name, speed_ms (m/s) and max_flight_min (minutes of battery) and, optionally, vehicle_type (fixed_wing or multirotor) and batteries (charged batteries for that UAV), e.g. a CSV file of your aircraft. When given it replaces UAVs available, flight speed and battery endurance (and VEHICLE_TYPE and BATTERIES where the column is filled); each UAV's turn radius and lead-in follow from its own speed. The plan chooses the launch order itself: sorting the table differently gives the same plan.</source>
      <translation>Tabela opcional para uma frota mista, uma linha por VANT, com as colunas name, speed_ms (m/s) e max_flight_min (minutos de bateria) e, opcionalmente, vehicle_type (fixed_wing ou multirotor) e batteries (baterias carregadas desse VANT), por exemplo um arquivo CSV das suas aeronaves. Quando informada, substitui VANTs disponíveis, velocidade de voo e autonomia da bateria (e VEHICLE_TYPE e BATTERIES onde a coluna estiver preenchida); o raio de curva e a entrada reta de cada VANT decorrem da sua própria velocidade. O plano escolhe ele mesmo a ordem de lançamento: ordenar a tabela de outro jeito dá o mesmo plano.</translation>
    </message>
    <message>
      <source>After each row the UAV turns to a row end on the same side of the area (or flies home), never diagonally across it, so every photo is taken flying along a row and there are no sharp turns. Typical: on (the default); off can shorten the mission a little.</source>
      <translation>Depois de cada faixa, o VANT faz a curva para uma extremidade de faixa do mesmo lado da área (ou volta para a base), nunca cruzando-a na diagonal, de modo que toda foto é tirada voando ao longo de uma faixa e não há curvas fechadas. Típico: ligado (o padrão); desligado pode encurtar um pouco a missão.</translation>
    </message>
    <message>
      <source>How the routes that do not set the mission time are tidied. Iterative (the default, right for most missions): once the longest route is fixed the others are planned again, so no UAV flies needless detours. None: only the longest route is optimised, the quickest to compute. Weighted: the mission time plus a penalty on the UAVs used or on their mean time.</source>
      <translation>Como são arrumadas as rotas que não determinam o tempo de missão. Iterativo (o padrão, adequado à maioria das missões): fixada a rota mais longa, as outras são planejadas de novo, e nenhum VANT faz desvios inúteis. Nenhum: só a rota mais longa é otimizada, o mais rápido de calcular. Ponderado: o tempo de missão mais uma penalidade sobre os VANTs usados ou sobre o seu tempo médio.</translation>
    </message>
    <message>
      <source>How the optimiser models the mission. Strong (the default): a good plan within seconds, then proof of how close it is to the best possible; usually it proves the best plan outright up to about 20 rows, and it never returns a plan worse than its first one. Paper: the model exactly as Avellar et al. publish it, for comparison; within the time limit it proves only small missions.</source>
      <translation>Como o otimizador modela a missão. Forte (o padrão): um bom plano em segundos e depois a prova de quão perto ele está do melhor possível; em geral prova o melhor plano até cerca de 20 faixas e nunca devolve um plano pior que o primeiro. Artigo: o modelo exatamente como Avellar et al. o publicam, para comparação; dentro do tempo limite só prova missões pequenas.</translation>
    </message>
    <message>
      <source>The optimisation engine. HiGHS (the default, from the highspy package) runs inside QGIS; CBC is the solver that comes with PuLP, for where highspy is not installed.</source>
      <translation>O mecanismo de otimização. O HiGHS (o padrão, do pacote highspy) roda dentro do QGIS; o CBC é o solver que vem com o PuLP, para onde o highspy não estiver instalado.</translation>
    </message>
    <message>
      <source>Seconds the optimiser may spend on the whole plan. A plan stopped by the limit is the best one found, reported with its status and gap, never called optimal. Typical: 30–120 s (the default is 60 s); more for large surveys.</source>
      <translation>Segundos que o otimizador pode gastar no plano inteiro. Um plano interrompido pelo limite é o melhor encontrado, informado com seu status e gap, nunca chamado de ótimo. Típico: 30–120 s (o padrão é 60 s); mais para levantamentos grandes.</translation>
    </message>
    <message>
      <source>Stop as soon as the plan is proven within this percentage of the best possible mission time. Typical: 0 % (the default: search until optimal or out of time); 1–5 % to finish large surveys sooner.</source>
      <translation>Para assim que o plano estiver comprovadamente dentro desta porcentagem do melhor tempo de missão possível. Típico: 0 % (o padrão: busca até o ótimo ou até acabar o tempo); 1–5 % para terminar antes levantamentos grandes.</translation>
    </message>
    <message>
      <source>How many charged batteries each UAV has at the base. With more than one, a UAV may land, have its battery swapped by an operator and fly again (a new sortie), as crews fly large fields; the plan chooses how many sorties each UAV flies, which rows each sortie covers and who swaps when. Typical: 1 (the default: one flight per UAV, the paper's problem) to 6.</source>
      <translation>Quantas baterias carregadas cada VANT tem na base. Com mais de uma, um VANT pode pousar, ter sua bateria trocada por um operador e voar de novo (um novo voo), como as equipes voam campos grandes; o plano escolhe quantos voos cada VANT faz, quais faixas cada voo cobre e quem troca quando. Típico: 1 (o padrão: um voo por VANT, o problema do artigo) a 6.</translation>
    </message>
    <message>
      <source>Minutes one operator needs, after a UAV has landed, to check it, swap its battery and launch it again. Only used when UAVs fly more than one sortie. Typical: 2–5 min (the default is 3 min).</source>
      <translation>Minutos de que um operador precisa, depois que um VANT pousa, para verificá-lo, trocar sua bateria e lançá-lo de novo. Só usado quando os VANTs fazem mais de um voo. Típico: 2–5 min (o padrão é 3 min).</translation>
    </message>
    <message>
      <source>Chargers at the base, each charging one battery at a time: a spent battery goes on a charger when it comes out of its UAV and can fly again once charged, so a UAV may fly more sorties than it has batteries. 0 (the default): no charging in the field.</source>
      <translation>Carregadores na base, cada um carregando uma bateria por vez: uma bateria gasta vai para um carregador quando sai do seu VANT e pode voar de novo depois de carregada, de modo que um VANT pode fazer mais voos do que tem baterias. 0 (o padrão): sem carga no campo.</translation>
    </message>
    <message>
      <source>Minutes a charger needs to charge one spent battery. Only used with CHARGERS. Typical: 45–90 min (the default is 60 min).</source>
      <translation>Minutos de que um carregador precisa para carregar uma bateria gasta. Só usado com CHARGERS. Típico: 45–90 min (o padrão é 60 min).</translation>
    </message>
    <message>
      <source>UAVs available (M)</source>
      <translation>VANTs disponíveis (M)</translation>
    </message>
    <message>
      <source>Operators (O)</source>
      <translation>Operadores (O)</translation>
    </message>
    <message>
      <source>Setup time per UAV (min)</source>
      <translation>Tempo de preparação por VANT (min)</translation>
    </message>
    <message>
      <source>Battery endurance (min)</source>
      <translation>Autonomia da bateria (min)</translation>
    </message>
    <message>
      <source>Flight speed (m/s)</source>
      <translation>Velocidade de voo (m/s)</translation>
    </message>
    <message>
      <source>Fleet table</source>
      <translation>Tabela da frota</translation>
    </message>
    <message>
      <source>Avoid crossing the area between rows</source>
      <translation>Evitar cruzar a área entre faixas</translation>
    </message>
    <message>
      <source>Route balancing</source>
      <translation>Balanceamento das rotas</translation>
    </message>
    <message>
      <source>MILP formulation</source>
      <translation>Formulação MILP</translation>
    </message>
    <message>
      <source>MILP solver</source>
      <translation>Solver MILP</translation>
    </message>
    <message>
      <source>Solver time limit (s)</source>
      <translation>Tempo limite do solver (s)</translation>
    </message>
    <message>
      <source>Accepted optimality gap (%)</source>
      <translation>Gap de otimalidade aceito (%)</translation>
    </message>
    <message>
      <source>Charged batteries per UAV</source>
      <translation>Baterias carregadas por VANT</translation>
    </message>
    <message>
      <source>Battery swap time (min)</source>
      <translation>Tempo de troca de bateria (min)</translation>
    </message>
    <message>
      <source>Field chargers</source>
      <translation>Carregadores no campo</translation>
    </message>
    <message>
      <source>Charge time (min)</source>
      <translation>Tempo de carga (min)</translation>
    </message>
    <message>
      <source>FLEET is empty: give one row per UAV, or leave it out to use UAVs available, speed and battery endurance.</source>
      <translation>FLEET está vazia: informe uma linha por VANT ou deixe-a de fora para usar VANTs disponíveis, velocidade de voo e autonomia da bateria.</translation>
    </message>
    <message>
      <source>Iterative: every UAV's route optimal (the paper's second strategy)</source>
      <translation>Iterativo: rota de cada VANT ótima (segunda estratégia do artigo)</translation>
    </message>
    <message>
      <source>None: only the longest route is optimised</source>
      <translation>Nenhum: só a rota mais longa é otimizada</translation>
    </message>
    <message>
      <source>Weighted: mission time + ρ·(UAVs used)</source>
      <translation>Ponderado: tempo de missão + ρ·(VANTs usados)</translation>
    </message>
    <message>
      <source>Weighted: mission time + ρ·(mean UAV time)</source>
      <translation>Ponderado: tempo de missão + ρ·(tempo médio por VANT)</translation>
    </message>
    <message>
      <source>Strong: fast plan, exact set partitioning, proven bounds (default)</source>
      <translation>Forte: plano rápido, particionamento exato em conjuntos, limites comprovados (padrão)</translation>
    </message>
    <message>
      <source>Paper: eqs. 5–16 exactly as published</source>
      <translation>Artigo: eqs. 5–16 exatamente como publicadas</translation>
    </message>
    <message>
      <source>FLEET row {row}: batteries must be a whole number from 1 to {limit}, got {value}.</source>
      <translation>FLEET linha {row}: batteries deve ser um número inteiro de 1 a {limit}, veio {value}.</translation>
    </message>
    <message>
      <source>FLEET lacks the column(s) {columns}; it needs name, speed_ms and max_flight_min.</source>
      <translation>Falta(m) em FLEET a(s) coluna(s) {columns}; são necessárias name, speed_ms e max_flight_min.</translation>
    </message>
    <message>
      <source>FLEET has {count} rows; one plan takes at most {limit} UAVs.</source>
      <translation>FLEET tem {count} linhas; um plano aceita no máximo {limit} VANTs.</translation>
    </message>
    <message>
      <source>FLEET row {row}: speed_ms and max_flight_min must be numbers.</source>
      <translation>Linha {row} de FLEET: speed_ms e max_flight_min devem ser números.</translation>
    </message>
    <message>
      <source>How the flight is timed. Realistic (the default): a fixed wing turns on arcs no tighter than its turn radius and flies straight lead-ins outside the area before and after each row; a multirotor stops at every corner; take-off climb, landing and the battery reserve count in every time. Paper: straight lines between row ends at one speed, with no climb, landing or reserve, to reproduce the paper's figures.</source>
      <translation>Como o voo é cronometrado. Realista (o padrão): uma asa fixa faz curvas em arcos não mais fechados que o seu raio de curva e voa entradas retas fora da área antes e depois de cada faixa; um multirrotor para em cada canto; subida após a decolagem, pouso e reserva de bateria contam em todo tempo. Artigo: linhas retas entre extremidades de faixa a uma só velocidade, sem subida, pouso nem reserva, para reproduzir os resultados do artigo.</translation>
    </message>
    <message>
      <source>Fixed wing (the default, the paper's aircraft): flies on at cruise speed, turns on arcs and lands on an approach along the landing heading. Multirotor: flies straight lines, stops at each corner, climbs and lands vertically over the base. A FLEET table's vehicle_type column sets it per UAV.</source>
      <translation>Asa fixa (o padrão, a aeronave do artigo): segue voando na velocidade de cruzeiro, faz curvas em arcos e pousa por uma aproximação no rumo de pouso. Multirrotor: voa em linhas retas, para em cada canto, sobe e pousa na vertical sobre a base. A coluna vehicle_type de uma tabela FLEET define o tipo por VANT.</translation>
    </message>
    <message>
      <source>Maximum bank angle (°)</source>
      <translation>Ângulo máximo de inclinação lateral (°)</translation>
    </message>
    <message>
      <source>Fixed wing: the steepest bank, in degrees, the autopilot may use in a turn; with the speed it gives the turn radius when TURN_RADIUS is empty (radius = speed² / (9.81·tan bank)). Typical: 25–35 degrees (the default is 30: 40 m at 15 m/s).</source>
      <translation>Asa fixa: o ângulo de inclinação lateral máximo, em graus, que o piloto automático pode usar numa curva; com a velocidade, ele dá o raio de curva quando TURN_RADIUS está vazio (raio = velocidade² / (9.81·tan inclinação)). Típico: 25–35 graus (o padrão é 30: 40 m a 15 m/s).</translation>
    </message>
    <message>
      <source>Turn radius (m)</source>
      <translation>Raio de curva (m)</translation>
    </message>
    <message>
      <source>Fixed wing: the tightest turn it flies, in metres, e.g. from a test flight or the autopilot's navigation settings. Empty (the default): from the speed and MAX_BANK. Where rows are closer than two turn radii the plan skips rows and comes back for them. Typical: 40–120 metres; 0 turns on the spot, as the paper.</source>
      <translation>Asa fixa: a curva mais fechada que ela voa, em metros, por exemplo obtida num voo de teste ou nas configurações de navegação do piloto automático. Vazio (o padrão): a partir da velocidade e de MAX_BANK. Onde as faixas estão mais próximas que dois raios de curva, o plano pula faixas e volta para elas depois. Típico: 40–120 metros; 0 faz a curva no lugar, como no artigo.</translation>
    </message>
    <message>
      <source>Lead-in and lead-out (m)</source>
      <translation>Entrada reta e saída reta (m)</translation>
    </message>
    <message>
      <source>Straight flight before and after each row, outside the area, camera off, so the aircraft is level and on the line when the first photo is taken. Empty (the default): fixed wing the longer of 30 metres and 3 seconds of flight (45 m at 15 m/s), the time to roll out of a turn; multirotor the distance to reach its speed from a stop, speed² / (2·acceleration) (20 m at 10 m/s). Typical: 20–60 metres.</source>
      <translation>Voo reto antes e depois de cada faixa, fora da área, com a câmera desligada, para que a aeronave esteja nivelada e sobre a linha quando a primeira foto for tirada. Vazio (o padrão): na asa fixa, o maior entre 30 metros e 3 segundos de voo (45 m a 15 m/s), o tempo para sair de uma curva; no multirrotor, a distância para atingir a sua velocidade a partir do repouso, velocidade² / (2·aceleração) (20 m a 10 m/s). Típico: 20–60 metros.</translation>
    </message>
    <message>
      <source>Climb rate (m/s)</source>
      <translation>Razão de subida (m/s)</translation>
    </message>
    <message>
      <source>Descent rate (m/s)</source>
      <translation>Razão de descida (m/s)</translation>
    </message>
    <message>
      <source>Acceleration (m/s²)</source>
      <translation>Aceleração (m/s²)</translation>
    </message>
    <message>
      <source>Share of the battery endurance never planned, in percent: every UAV lands with at least this much left for wind, a go-around or a hold. Typical: 15–30 percent (the default is 20 %).</source>
      <translation>Parcela da autonomia da bateria que nunca é planejada, em porcentagem: todo VANT pousa com pelo menos isso de sobra para vento, uma arremetida ou uma espera. Típico: 15–30 por cento (o padrão é 20 %).</translation>
    </message>
    <message>
      <source>Landing heading (°)</source>
      <translation>Rumo de pouso (°)</translation>
    </message>
    <message>
      <source>Fixed wing: the direction it lands in (and takes off in), degrees clockwise from north, into the wind of the day. Empty (the default): along the rows. Typical: the runway or the wind direction, 0–360 degrees.</source>
      <translation>Asa fixa: a direção em que ela pousa (e decola), em graus no sentido horário a partir do norte, contra o vento do dia. Vazio (o padrão): ao longo das faixas. Típico: a direção da pista ou do vento, 0–360 graus.</translation>
    </message>
    <message>
      <source>Flight model</source>
      <translation>Modelo de voo</translation>
    </message>
    <message>
      <source>Vehicle type</source>
      <translation>Tipo de veículo</translation>
    </message>
    <message>
      <source>Battery reserve (%)</source>
      <translation>Reserva de bateria (%)</translation>
    </message>
    <message>
      <source>BATTERY_RESERVE must be from 0 % to less than 100 %.</source>
      <translation>BATTERY_RESERVE deve ser maior ou igual a 0 % e menor que 100 %.</translation>
    </message>
    <message>
      <source>Realistic: turns, lead-ins, climb, landing and battery reserve (default)</source>
      <translation>Realista: curvas, entradas retas, subida, pouso e reserva de bateria (padrão)</translation>
    </message>
    <message>
      <source>Paper: straight lines at one speed, as Avellar et al. 2015</source>
      <translation>Artigo: linhas retas a uma só velocidade, como em Avellar et al. 2015</translation>
    </message>
    <message>
      <source>Fixed wing</source>
      <translation>Asa fixa</translation>
    </message>
    <message>
      <source>Multirotor</source>
      <translation>Multirrotor</translation>
    </message>
    <message>
      <source>How fast it climbs after take-off to the flight altitude, in metres per second; a fixed wing climbs straight ahead along the landing heading, a multirotor straight up over the base. Empty (the default): {fw} m/s fixed wing, {mr} m/s multirotor. Typical: 2–5 metres per second.</source>
      <translation>Com que rapidez o VANT sobe após a decolagem até a altura de voo, em metros por segundo; uma asa fixa sobe em linha reta à frente no rumo de pouso, um multirrotor sobe na vertical sobre a base. Vazio (o padrão): {fw} m/s para asa fixa, {mr} m/s para multirrotor. Típico: 2–5 metros por segundo.</translation>
    </message>
    <message>
      <source>How fast it descends to land, in metres per second: a fixed wing on a straight approach to the base along the landing heading, a multirotor straight down onto it. Empty (the default): {fw} m/s fixed wing (a 7.6° glide at 15 m/s), {mr} m/s multirotor. Typical: 1–3 metres per second.</source>
      <translation>Com que rapidez o VANT desce para pousar, em metros por segundo: uma asa fixa numa aproximação em linha reta até a base no rumo de pouso, um multirrotor na vertical até ela. Vazio (o padrão): {fw} m/s para asa fixa (uma planagem de 7.6° a 15 m/s), {mr} m/s para multirrotor. Típico: 1–3 metros por segundo.</translation>
    </message>
    <message>
      <source>Multirotor: how hard it speeds up and brakes at each corner, in metres per second squared. Empty (the default): {a} m/s², ArduCopter's default. Typical: 1–5 metres per second squared.</source>
      <translation>Multirrotor: com que intensidade ele acelera e freia em cada canto, em metros por segundo ao quadrado. Vazio (o padrão): {a} m/s², o padrão do ArduCopter. Típico: 1–5 metros por segundo ao quadrado.</translation>
    </message>
    <message>
      <source>FLEET row {row}: vehicle_type "{value}" is neither fixed_wing nor multirotor.</source>
      <translation>Linha {row} de FLEET: vehicle_type "{value}" não é fixed_wing nem multirotor.</translation>
    </message>
    <message>
      <source>{name} must be one of {names} (or its number, 0 to {last}); it is "{value}".</source>
      <translation>{name} deve ser um de {names} (ou o seu número, de 0 a {last}); é "{value}".</translation>
    </message>
    <message>
      <source>Scripts may give the name instead of the number: {names}.</source>
      <translation>Scripts podem dar o nome em vez do número: {names}.</translation>
    </message>
    <message>
      <source>Whole seconds between two positions of a UAV in the positions layer, from take-off to landing (on the mission clock's whole seconds). The default, 5 s, plays a mission smoothly in QGIS's temporal controller (set its step to the same); 1 s for a close look at turns and holds, 30 s or more for a long mission.</source>
      <translation>Segundos inteiros entre duas posições de um VANT na camada de posições, da decolagem ao pouso (nos segundos inteiros do relógio da missão). O padrão, 5 s, reproduz uma missão de forma fluida no controlador temporal do QGIS (ajuste o passo dele para o mesmo valor); 1 s para ver de perto as curvas e as esperas, 30 s ou mais para uma missão longa.</translation>
    </message>
    <message>
      <source>When the operators start preparing the first UAV (minute 0 of the plan), local time: the positions' times are this plus their minutes. Empty: today at 09:00 local time.</source>
      <translation>Quando os operadores começam a preparar o primeiro VANT (minuto 0 do plano), na hora local: os horários das posições são este mais os seus minutos. Vazio: hoje às 09:00, hora local.</translation>
    </message>
    <message>
      <source>Optional: where each launched UAV is every POSITION_STEP seconds from take-off to landing, as 3-D points along its route, with its launch order, name, minutes from mission start, date and time, height above the base and what it is doing (departure, row, turn, return, hold, landing). Loaded in QGIS it is time-enabled on its time field: open the temporal controller (View ▸ Panels ▸ Temporal Controller), press play and watch the mission fly.</source>
      <translation>Opcional: onde cada VANT lançado está a cada POSITION_STEP segundos, da decolagem ao pouso, como pontos 3D ao longo da sua rota, com a sua ordem de lançamento, nome, minutos desde o início da missão, data e hora, altura acima da base e o que está fazendo (partida, faixa, curva, retorno, espera, pouso). Carregada no QGIS, ela tem o tempo ativado no seu campo de hora: abra o controlador temporal (Exibir ▸ Painéis ▸ Controlador temporal), aperte play e veja a missão voar.</translation>
    </message>
    <message>
      <source>Time step of the positions (s)</source>
      <translation>Passo de tempo das posições (s)</translation>
    </message>
    <message>
      <source>Mission start (date and time)</source>
      <translation>Início da missão (data e hora)</translation>
    </message>
    <message>
      <source>UAV positions over time</source>
      <translation>Posições dos VANTs ao longo do tempo</translation>
    </message>
    <message>
      <source>No two UAVs are ever in one altitude band in the air.</source>
      <translation>Nunca há dois VANTs no ar num mesmo nível de altitude.</translation>
    </message>
    <message>
      <source>Mission time {minutes:.2f} min with {count} UAV(s); solver status: {status}.</source>
      <translation>Tempo de missão de {minutes:.2f} min com {count} VANT(s); status do solver: {status}.</translation>
    </message>
    <message>
      <source>Proven lower bound {bound:.2f} min: the plan is at most {gap:.2f} % above the best possible mission time.</source>
      <translation>Limite inferior comprovado de {bound:.2f} min: o plano está no máximo {gap:.2f} % acima do melhor tempo de missão possível.</translation>
    </message>
    <message>
      <source>{sorties} sorties in all, {swaps} battery swaps between them.</source>
      <translation>{sorties} voos ao todo, {swaps} trocas de bateria entre eles.</translation>
    </message>
    <message>
      <source>UAV {k} ({name}), sortie {s}: {rows} rows, take-off {launch:.1f} min, flight {flight:.1f} min, lands {land:.1f} min, battery {battery:.0f} %.</source>
      <translation>VANT {k} ({name}), voo {s}: {rows} faixas, decolagem {launch:.1f} min, voo {flight:.1f} min, pousa {land:.1f} min, bateria {battery:.0f} %.</translation>
    </message>
    <message>
      <source>Spacing the take-offs and landings and keeping the UAVs apart: mission time {before:.2f} → {after:.2f} min.</source>
      <translation>Espaçando as decolagens e os pousos e mantendo os VANTs afastados: tempo de missão {before:.2f} → {after:.2f} min.</translation>
    </message>
    <message>
      <source>Least separation between two UAVs in one altitude band: {distance:.1f} m.</source>
      <translation>Menor separação entre dois VANTs num mesmo nível de altitude: {distance:.1f} m.</translation>
    </message>
    <message>
      <source>UAVs {a} and {b} come within {distance:.1f} m of each other ({limit:g} m asked) from {start:.2f} to {end:.2f} min.</source>
      <translation>Os VANTs {a} e {b} chegam a {distance:.1f} m um do outro ({limit:g} m pedidos) de {start:.2f} a {end:.2f} min.</translation>
    </message>
    <message>
      <source>UAV Coverage Planner</source>
      <translation>UAV Coverage Planner</translation>
    </message>
    <message>
      <source>UAV Coverage Planner {version}</source>
      <translation>UAV Coverage Planner {version}</translation>
    </message>
    <message>
      <source>Click the point on the map or type it as 'x,y [EPSG:code]' with real coordinates.</source>
      <translation>Clique no ponto no mapa ou digite-o como 'x,y [EPSG:código]' com coordenadas reais.</translation>
    </message>
    <message>
      <source>{label} ({name}) has no finite coordinates ({x}, {y}). {fix}</source>
      <translation>{label} ({name}) não tem coordenadas finitas ({x}, {y}). {fix}</translation>
    </message>
    <message>
      <source>{label} ({name}) at ({x:g}, {y:g}) is outside the valid range of {crs} (latitude -90 to 90°, longitude -180 to 180°). Check the coordinates, their order (x,y: longitude first) and the CRS. {fix}</source>
      <translation>{label} ({name}) em ({x:g}, {y:g}) está fora do intervalo válido de {crs} (latitude de -90 a 90°, longitude de -180 a 180°). Confira as coordenadas, a ordem delas (x,y: longitude primeiro) e o SRC. {fix}</translation>
    </message>
    <message>
      <source>{parameter} has no features (or none selected while 'Selected features only' is on). Give a layer with at least one polygon.</source>
      <translation>{parameter} não tem feições (ou nenhuma está selecionada com 'Apenas feições selecionadas' ativado). Informe uma camada com pelo menos um polígono.</translation>
    </message>
    <message>
      <source>Could not write a feature: {error}</source>
      <translation>Não foi possível gravar uma feição: {error}</translation>
    </message>
    <message>
      <source>{parameter}: a feature's geometry cannot be read ({reason}); fix it, e.g. with 'Fix geometries' or by closing its rings.</source>
      <translation>{parameter}: a geometria de uma feição não pode ser lida ({reason}); corrija-a, por exemplo com 'Corrigir geometrias' ou fechando os seus anéis.</translation>
    </message>
    <message>
      <source>Time between photos (s)</source>
      <translation>Tempo entre fotos (s)</translation>
    </message>
    <message>
      <source>Exact area (split rows at concavities and holes)</source>
      <translation>Área exata (divide as faixas em concavidades e buracos)</translation>
    </message>
    <message>
      <source>Convex hull (the paper)</source>
      <translation>Envoltória convexa (como no artigo)</translation>
    </message>
    <message>
      <source>Width of the camera's image sensor, in millimetres, on the side that lies across the flight direction (see the camera's data sheet). With the focal length and the altitude it sets how wide a strip each row photographs. Needed with a Custom camera; with a CAMERA preset leave it empty (the default) to use the preset's, or type a value to replace it. Typical: 6.17 mm for a 1/2.3" compact camera, 13.2 mm for a 1" drone camera, about 23.5 mm for APS-C.</source>
      <translation>Largura do sensor de imagem da câmera, em milímetros, no lado transversal à direção de voo (veja a ficha técnica da câmera). Com a distância focal e a altura, define a largura da faixa de terreno que cada faixa fotografa. Necessária com uma câmera personalizada; com uma predefinição em CAMERA, deixe vazio (o padrão) para usar a da predefinição, ou digite um valor para substituí-la. Típico: 6,17 mm para uma câmera compacta de 1/2,3", 13,2 mm para uma câmera de drone de 1", cerca de 23,5 mm para APS-C.</translation>
    </message>
    <message>
      <source>Real focal length of the lens, in millimetres, not the 35 mm equivalent many drone data sheets print. A longer lens photographs a narrower strip in more detail, so it needs more rows. Needed with a Custom camera; with a CAMERA preset leave it empty (the default) to use the preset's. Typical: 5.0 mm on a compact camera, 8.8 mm on a 1" drone camera, 16–35 mm on a mirrorless camera.</source>
      <translation>Distância focal real da lente, em milímetros, e não o equivalente em 35 mm que muitas fichas técnicas de drones trazem. Uma lente mais longa fotografa uma faixa mais estreita com mais detalhe e, por isso, precisa de mais faixas. Necessária com uma câmera personalizada; com uma predefinição em CAMERA, deixe vazio (o padrão) para usar a da predefinição. Típico: 5,0 mm numa câmera compacta, 8,8 mm numa câmera de drone de 1", 16–35 mm numa câmera mirrorless.</translation>
    </message>
    <message>
      <source>Height above the take-off point at which the UAVs fly and photograph, in metres. Leave it empty to fly the altitude that gives the target GSD, or, without a target GSD, 120 m (the default). If you give both, they must agree within 1 %. 60–120 m is typical for mapping; higher covers more ground per row but gives coarser pixels. Mind the legal ceiling where you fly (often 120 m).</source>
      <translation>Altura acima do ponto de decolagem em que os VANTs voam e fotografam, em metros. Deixe vazio para voar a altura que dá o GSD desejado ou, sem GSD desejado, 120 m (o padrão). Se você informar os dois, eles devem concordar dentro de 1 %. 60–120 m é o típico para mapeamento; mais alto cobre mais terreno por faixa, mas dá pixels mais grosseiros. Respeite o teto legal onde você voa (muitas vezes 120 m).</translation>
    </message>
    <message>
      <source>The ground size of one pixel you want in the photos, in centimetres per pixel: the plan flies the altitude that gives it with this camera (it needs the image width, which every CAMERA preset has). Leave ALTITUDE empty when you give it. Typical: 1–3 cm per pixel for photogrammetry, about 8 cm per pixel for a multispectral crop survey; empty by default (the altitude is then ALTITUDE).</source>
      <translation>O tamanho no terreno de um pixel que você quer nas fotos, em centímetros por pixel: o plano voa a altura que o dá com esta câmera (ela precisa da largura da imagem, que toda predefinição em CAMERA tem). Deixe ALTITUDE vazio quando informá-lo. Típico: 1–3 cm por pixel para fotogrametria, cerca de 8 cm por pixel para um levantamento multiespectral de lavoura; vazio por padrão (a altura é então ALTITUDE).</translation>
    </message>
    <message>
      <source>Height of the image sensor, in millimetres, on the side that lies along the flight direction (see the data sheet). It sets how long a stretch of ground each photo covers along the row, so how far apart the photos are taken for the front overlap: the plan writes that camera trigger distance into the mission files and counts the photos. Leave it empty to work it out from the image width and height in pixels, or, without those, from the 4:3 shape of most survey cameras' sensors (three quarters of the sensor width); the log says which was used. Typical: 4.55 mm for a 1/2.3" sensor, 8.8 mm for a 1" sensor.</source>
      <translation>Altura do sensor de imagem, em milímetros, no lado que fica ao longo da direção de voo (veja a ficha técnica). Ela define o comprimento do trecho de terreno que cada foto cobre ao longo da faixa e, portanto, a distância entre as fotos para a sobreposição frontal: o plano grava essa distância de disparo da câmera nos arquivos de missão e conta as fotos. Deixe vazio para calculá-la a partir da largura e da altura da imagem em pixels ou, sem elas, a partir do formato 4:3 dos sensores da maioria das câmeras de levantamento (três quartos da largura do sensor); o log informa qual foi usado. Típico: 4.55 mm para um sensor de 1/2.3", 8.8 mm para um sensor de 1".</translation>
    </message>
    <message>
      <source>Width of one photo in pixels, across the flight direction. With it the plan reports the ground sample distance (GSD: the ground size of one pixel) at this altitude. Typical: 4608 px for a 16 MP compact camera, 5472 px for a 20 MP 1" camera.</source>
      <translation>Largura de uma foto em pixels, transversal à direção de voo. Com ela o plano informa a distância de amostragem no solo (GSD: o tamanho de um pixel no terreno) nesta altura. Típico: 4608 px para uma câmera compacta de 16 MP, 5472 px para uma câmera de 1" de 20 MP.</translation>
    </message>
    <message>
      <source>Height of one photo in pixels, along the flight direction. With the image width it gives the photo's shape, and so the sensor height when that is left empty: the plan then spaces the photos along the rows by it. Without both, a 4:3 shape is assumed, the shape of most survey cameras' sensors. If the sensor height is given too, the two must agree within 2 %; set the camera to its sensor's own shape (a 16:9 photo uses only part of a 4:3 sensor). Typical: 3456 px for a 16 MP compact camera, 3648 px for a 20 MP 1" camera.</source>
      <translation>Altura de uma foto em pixels, ao longo da direção de voo. Com a largura da imagem, ela dá o formato da foto e, assim, a altura do sensor quando esta fica vazia: o plano então espaça as fotos ao longo das faixas a partir dela. Sem ambas, assume-se um formato 4:3, o formato dos sensores da maioria das câmeras de levantamento. Se a altura do sensor também for informada, as duas devem concordar dentro de 2 %; configure a câmera para o formato do próprio sensor (uma foto 16:9 usa só parte de um sensor 4:3). Típico: 3456 px para uma câmera compacta de 16 MP, 3648 px para uma câmera de 1" de 20 MP.</translation>
    </message>
    <message>
      <source>The field or search area to photograph: a polygon layer, typically a boundary drawn over imagery. Several polygons, multi-part polygons and holes are flown together in one plan. Any CRS: distances are worked in metres (in the layer's own CRS when it is a metric projection accurate there, else in the UTM zone of the area) and the results come back in the layer's CRS.</source>
      <translation>O talhão ou a área de busca a fotografar: uma camada de polígonos, em geral um contorno desenhado sobre uma imagem. Vários polígonos, polígonos multipartes e buracos são voados juntos num só plano. Qualquer SRC: as distâncias são calculadas em metros (no próprio SRC da camada quando ele é uma projeção métrica precisa ali, senão na zona UTM da área) e os resultados voltam no SRC da camada.</translation>
    </message>
    <message>
      <source>How much the photos of neighbouring rows overlap, in percent (0 to under 100). More overlap means more rows, closer together, and a longer mission, but a sturdier mosaic. Typical: 60–70 % for photogrammetry and 3-D models, 20–30 % for a visual search or a quick look (the default is 30 %).</source>
      <translation>Quanto as fotos de faixas vizinhas se sobrepõem, em porcentagem (de 0 a menos de 100). Mais sobreposição significa mais faixas, mais próximas, e uma missão mais longa, mas um mosaico mais robusto. Típico: 60–70 % para fotogrametria e modelos 3D, 20–30 % para uma busca visual ou uma visão rápida (o padrão é 30 %).</translation>
    </message>
    <message>
      <source>Heading the rows are flown along, in degrees clockwise from grid north: 0 gives north–south rows, 90 east–west rows. Leave it empty (the default) to let the plugin lay the rows across the area's smallest width, which gives the fewest rows and turns. Set it to fly into the wind, along crop rows or along a slope.</source>
      <translation>Rumo ao longo do qual as faixas são voadas, em graus no sentido horário a partir do norte da quadrícula: 0 dá faixas norte–sul, 90 faixas leste–oeste. Deixe vazio (o padrão) para o complemento traçar as faixas transversais à menor largura da área, o que dá o menor número de faixas e curvas. Informe-o para voar contra o vento, ao longo das linhas de plantio ou ao longo de uma encosta.</translation>
    </message>
    <message>
      <source>How the rows follow the outline. Exact (the default, right for most fields): rows stop at the boundary, so concave fields and holes (ponds, buildings) get split rows and nothing outside the area is flown. Convex hull: the area's outer envelope is flown, as in the paper: fewer, simpler rows, but the ground in the concavities is photographed too.</source>
      <translation>Como as faixas seguem o contorno. Exata (o padrão, adequado à maioria dos talhões): as faixas param no limite, de modo que talhões côncavos e buracos (açudes, construções) recebem faixas divididas e nada fora da área é voado. Envoltória convexa: voa-se a envoltória externa da área, como no artigo: faixas em menor número e mais simples, mas o terreno nas concavidades também é fotografado.</translation>
    </message>
    <message>
      <source>How much consecutive photos along a row overlap, in percent (0 to under 100); it sets how often the camera triggers (the photo spacing along the rows, shown in the log). Typical: 70–80 % for photogrammetry (the default is 70 %), 50–60 % for a visual search.</source>
      <translation>Quanto fotos consecutivas ao longo de uma faixa se sobrepõem, em porcentagem (de 0 a menos de 100); define com que frequência a câmera dispara (o espaçamento entre fotos ao longo das faixas, mostrado no log). Típico: 70–80 % para fotogrametria (o padrão é 70 %), 50–60 % para uma busca visual.</translation>
    </message>
    <message>
      <source>Safety limit on the number of rows: an area, altitude and overlap that would need more stop with a message instead of planning for hours. The default, 2000 rows, is plenty for any real survey; a lower limit catches a wrong unit (feet, inches) early.</source>
      <translation>Limite de segurança para o número de faixas: uma área, altura e sobreposição que exigiriam mais param com uma mensagem em vez de planejar por horas. O padrão, 2000 faixas, basta para qualquer levantamento real; um limite menor detecta cedo uma unidade errada (pés, polegadas).</translation>
    </message>
    <message>
      <source>Flight altitude above ground (m)</source>
      <translation>Altura de voo acima do solo (m)</translation>
    </message>
    <message>
      <source>Ground sample distance (cm/px)</source>
      <translation>Distância de amostragem no solo – GSD (cm/px)</translation>
    </message>
    <message>
      <source>Footprint width across track (m)</source>
      <translation>Largura imageada transversal (m)</translation>
    </message>
    <message>
      <source>Camera trigger distance along the rows (m)</source>
      <translation>Distância de disparo da câmera ao longo das faixas (m)</translation>
    </message>
    <message>
      <source>Photos over all rows</source>
      <translation>Fotos em todas as faixas</translation>
    </message>
    <message>
      <source>Camera</source>
      <translation>Câmera</translation>
    </message>
    <message>
      <source>Sensor width (mm)</source>
      <translation>Largura do sensor (mm)</translation>
    </message>
    <message>
      <source>Focal length (mm)</source>
      <translation>Distância focal (mm)</translation>
    </message>
    <message>
      <source>Target ground sample distance (cm/px)</source>
      <translation>Distância de amostragem no solo desejada (cm/px)</translation>
    </message>
    <message>
      <source>Sensor height (mm)</source>
      <translation>Altura do sensor (mm)</translation>
    </message>
    <message>
      <source>Image width (px)</source>
      <translation>Largura da imagem (px)</translation>
    </message>
    <message>
      <source>Image height (px)</source>
      <translation>Altura da imagem (px)</translation>
    </message>
    <message>
      <source>Area to cover</source>
      <translation>Área a cobrir</translation>
    </message>
    <message>
      <source>Side overlap (%)</source>
      <translation>Sobreposição lateral (%)</translation>
    </message>
    <message>
      <source>Area mode</source>
      <translation>Modo da área</translation>
    </message>
    <message>
      <source>Front overlap (%)</source>
      <translation>Sobreposição frontal (%)</translation>
    </message>
    <message>
      <source>Maximum number of rows</source>
      <translation>Número máximo de faixas</translation>
    </message>
    <message>
      <source>The camera on the UAVs, from a table of common survey cameras: its sensor size, focal length, image size and shortest time between photos, each number with its source in the plugin's resources/cameras.csv. Custom (the default) uses the sensor values below instead. Any sensor value you type (width, focal length, height, image size) replaces the camera's own, and the log says which values came from where. Your own cameras: a CSV file with the same columns at {path}; they are offered after the plugin is reloaded, and a line with a mistake is left out with a warning naming the line.</source>
      <translation>A câmera dos VANTs, de uma tabela de câmeras de levantamento comuns: o tamanho do sensor, a distância focal, o tamanho da imagem e o menor tempo entre fotos, cada número com a sua fonte no resources/cameras.csv do complemento. Personalizada (o padrão) usa os valores de sensor abaixo. Qualquer valor de sensor que você digitar (largura, distância focal, altura, tamanho da imagem) substitui o da própria câmera, e o log informa de onde veio cada valor. As suas próprias câmeras: um arquivo CSV com as mesmas colunas em {path}; elas são oferecidas depois que o complemento é recarregado, e uma linha com erro fica de fora com um aviso que indica a linha.</translation>
    </message>
    <message>
      <source>Custom: the sensor values below</source>
      <translation>Personalizada: os valores de sensor abaixo</translation>
    </message>
    <message>
      <source>The camera needs at least {interval:g} s between photos: with photos {spacing:.1f} m apart, fly at {speed:.1f} m/s or slower.</source>
      <translation>A câmera precisa de pelo menos {interval:g} s entre fotos: com fotos a {spacing:.1f} m uma da outra, voe a {speed:.1f} m/s ou mais devagar.</translation>
    </message>
    <message>
      <source>CAMERA "{id}" is no longer in the camera tables (the plugin's and {path}): choose another camera, or reload the plugin after editing your table.</source>
      <translation>CAMERA "{id}" não está mais nas tabelas de câmeras (a do complemento e {path}): escolha outra câmera, ou recarregue o complemento depois de editar a sua tabela.</translation>
    </message>
    <message>
      <source>How the UAVs of the plan are kept apart. Full layers (the default): UAV k flies at ALTITUDE + (k − 1)·ALTITUDE_STEP, rows included; the rows are laid out for the lowest, so the photos still overlap at every layer (the higher UAVs photograph a little coarser: the log gives the GSD range); take-offs LAUNCH_INTERVAL and landings LANDING_INTERVAL apart, an early UAV holding at its approach; any conflict left delays a take-off. Off: one altitude for all and no spacing, as the paper; conflicts are still listed. Transit layers: every row at ALTITUDE (one GSD), and UAV k's climb, way to its first row, way home, hold and approach at ALTITUDE + k·ALTITUDE_STEP; over the field the UAVs share one altitude, so more take-offs may be delayed.</source>
      <translation>Como os VANTs do plano são mantidos afastados. Camadas completas (o padrão): o VANT k voa a ALTITUDE + (k − 1)·ALTITUDE_STEP, faixas incluídas; as faixas são traçadas para o mais baixo, de modo que as fotos ainda se sobrepõem em todas as camadas (os VANTs mais altos fotografam com um pouco menos de detalhe: o log dá o intervalo de GSD); decolagens a LAUNCH_INTERVAL e pousos a LANDING_INTERVAL de intervalo, com um VANT adiantado em espera na sua aproximação; qualquer conflito que reste atrasa uma decolagem. Desligado: uma só altitude para todos e sem espaçamento, como no artigo; os conflitos continuam sendo listados. Camadas de trânsito: todas as faixas em ALTITUDE (um só GSD), e a subida do VANT k, o trajeto até a sua primeira faixa, o trajeto de volta, a espera e a aproximação em ALTITUDE + k·ALTITUDE_STEP; sobre o talhão os VANTs compartilham uma só altitude, então mais decolagens podem ser atrasadas.</translation>
    </message>
    <message>
      <source>Least horizontal distance, in metres, between two UAVs flying less than ALTITUDE_STEP apart in height. Typical: 30–100 metres (the default is 50 m); add your GPS error and the wind's drift, which the plan does not know.</source>
      <translation>Menor distância horizontal, em metros, entre dois VANTs voando a menos de ALTITUDE_STEP de diferença de altura. Típico: 30–100 metros (o padrão é 50 m); some o erro do seu GPS e a deriva do vento, que o plano não conhece.</translation>
    </message>
    <message>
      <source>Height between two UAVs' altitude layers, in metres: two UAVs this far apart vertically are separated whatever their distance. Typical: 10–20 metres (the default is 10 m).</source>
      <translation>Altura entre as camadas de altitude de dois VANTs, em metros: dois VANTs a essa distância na vertical estão separados qualquer que seja a sua distância. Típico: 10–20 metros (o padrão é 10 m).</translation>
    </message>
    <message>
      <source>Least time, in seconds, between two take-offs from the base, even when several operators have UAVs ready at once (they then launch one after the other; the optimiser counts it). Typical: 20–60 seconds (the default is 30 s).</source>
      <translation>Menor tempo, em segundos, entre duas decolagens da base, mesmo quando vários operadores têm VANTs prontos ao mesmo tempo (eles então lançam um após o outro; o otimizador leva isso em conta). Típico: 20–60 segundos (o padrão é 30 s).</translation>
    </message>
    <message>
      <source>Least time, in seconds, between two landings at the base; a UAV that arrives sooner holds at the start of its approach at its own altitude (a fixed wing circles, a multirotor hovers), counted in its flight time and battery. Typical: 20–60 seconds (the default is 30 s).</source>
      <translation>Menor tempo, em segundos, entre dois pousos na base; um VANT que chega antes fica em espera no início da sua aproximação, na sua própria altitude (uma asa fixa circula, um multirrotor paira), o que conta no seu tempo de voo e na bateria. Típico: 20–60 segundos (o padrão é 30 s).</translation>
    </message>
    <message>
      <source>Separation</source>
      <translation>Separação</translation>
    </message>
    <message>
      <source>Separation distance (m)</source>
      <translation>Distância de separação (m)</translation>
    </message>
    <message>
      <source>Altitude step (m)</source>
      <translation>Degrau de altitude (m)</translation>
    </message>
    <message>
      <source>Time between take-offs (s)</source>
      <translation>Tempo entre decolagens (s)</translation>
    </message>
    <message>
      <source>Time between landings (s)</source>
      <translation>Tempo entre pousos (s)</translation>
    </message>
    <message>
      <source>Transit layers: climb, transits, hold and return on each UAV's own altitude, rows at ALTITUDE</source>
      <translation>Camadas de trânsito: subida, trânsitos, espera e retorno na altitude própria de cada VANT, faixas em ALTITUDE</translation>
    </message>
    <message>
      <source>Full layers: each UAV flies everything at its own altitude (default)</source>
      <translation>Camadas completas: cada VANT voa tudo na sua própria altitude (padrão)</translation>
    </message>
    <message>
      <source>Off: the paper's plan, conflicts only reported</source>
      <translation>Desligado: o plano do artigo, conflitos apenas informados</translation>
    </message>
    <message>
      <source>, GSD {low:.2f}–{high:.2f} cm/px</source>
      <translation>, GSD {low:.2f}–{high:.2f} cm/px</translation>
    </message>
    <message>
      <source>Altitude layers: UAVs at {low:g}–{high:g} m (one layer each; the rows are laid out for {low:g} m, so the higher ones overlap more){detail}.</source>
      <translation>Camadas de altitude: VANTs a {low:g}–{high:g} m (uma camada cada; as faixas são traçadas para {low:g} m, de modo que as fotos dos mais altos se sobrepõem mais){detail}.</translation>
    </message>
    <message>
      <source>Flat: one altitude above the base</source>
      <translation>Plano: uma altura acima da base</translation>
    </message>
    <message>
      <source>One altitude above sea level per row</source>
      <translation>Uma altitude acima do nível do mar por faixa</translation>
    </message>
    <message>
      <source>Terrain following along each row</source>
      <translation>Seguindo o terreno ao longo de cada faixa</translation>
    </message>
    <message>
      <source>Optional: a raster of the ground's elevation in metres above sea level (SRTM, Copernicus DEM, a drone survey's DSM) covering the area, the base and the way between them, in any CRS. With it the plan knows the ground: the rows are spaced for the footprint where the UAV is lowest above the ground, every flown line is checked against MIN_CLEARANCE, and the layers and the KML give heights above sea level. Empty: the ground is taken as flat at the base's level.</source>
      <translation>Opcional: um raster da elevação do solo em metros acima do nível do mar (SRTM, Copernicus DEM, o MDS de um levantamento com drone) cobrindo a área, a base e o caminho entre elas, em qualquer SRC. Com ele o plano conhece o terreno: as faixas são espaçadas para a largura imageada onde o VANT fica mais baixo sobre o solo, cada linha voada é verificada contra MIN_CLEARANCE, e as camadas e o KML dão alturas acima do nível do mar. Vazio: o solo é tomado como plano, no nível da base.</translation>
    </message>
    <message>
      <source>How the altitude follows the ground (with a DEM). Flat (the default): ALTITUDE above the base everywhere; where the ground is higher than the base the photos shrink, so the rows are spaced for the highest ground. One altitude per row: each row flown level at ALTITUDE above the highest ground under its photos (the easiest for the autopilot, coarser pixels over valleys). Terrain following: waypoints along each row at most TERRAIN_SPACING apart, at ALTITUDE above the DEM (one pixel size everywhere; a fixed wing flies higher where the ground is steeper than it can climb).</source>
      <translation>Como a altura acompanha o terreno (com um DEM). Plano (o padrão): ALTITUDE acima da base em todo lugar; onde o solo é mais alto que a base as fotos encolhem, então as faixas são espaçadas para o terreno mais alto. Uma altitude por faixa: cada faixa voada nivelada a ALTITUDE acima do terreno mais alto sob as suas fotos (o mais simples para o piloto automático, pixels maiores sobre os vales). Seguindo o terreno: waypoints ao longo de cada faixa a no máximo TERRAIN_SPACING uns dos outros, a ALTITUDE acima do DEM (um só tamanho de pixel em todo lugar; uma asa fixa voa mais alto onde o terreno é mais íngreme do que ela consegue subir).</translation>
    </message>
    <message>
      <source>Greatest distance between two points where the DEM is read, in metres: along and across the rows' photos, along every flown line for the clearance check, and between two waypoints of a terrain-following row. Shorter follows the ground more closely with more waypoints. Typical: the DEM's cell size to 30 m; the default is 20 m.</source>
      <translation>Maior distância entre dois pontos onde o DEM é lido, em metros: ao longo e através das fotos das faixas, ao longo de cada linha voada para a verificação da distância ao solo, e entre dois waypoints de uma faixa que segue o terreno. Menor segue o terreno mais de perto, com mais waypoints. Típico: do tamanho da célula do DEM a 30 m; o padrão é 20 m.</translation>
    </message>
    <message>
      <source>The least height above the ground, in metres, anywhere in flight but the take-off and the landing at the base (with a DEM): a plan that would come lower (over a hill between the base and the area, say) stops with a message saying where. Mind trees, masts and the DEM's own error. Typical: 30–50 m; the default is 30 m.</source>
      <translation>A menor altura acima do solo, em metros, em qualquer ponto do voo exceto a decolagem e o pouso na base (com um DEM): um plano que passaria mais baixo (sobre um morro entre a base e a área, por exemplo) para com uma mensagem dizendo onde. Considere árvores, torres e o erro do próprio DEM. Típico: 30–50 m; o padrão é 30 m.</translation>
    </message>
    <message>
      <source>Elevation model (DEM)</source>
      <translation>Modelo de elevação (DEM)</translation>
    </message>
    <message>
      <source>Terrain mode</source>
      <translation>Modo de terreno</translation>
    </message>
    <message>
      <source>Terrain sampling distance (m)</source>
      <translation>Distância de amostragem do terreno (m)</translation>
    </message>
    <message>
      <source>Minimum clearance above the ground (m)</source>
      <translation>Distância mínima ao solo (m)</translation>
    </message>
    <message>
      <source>TERRAIN_MODE flat measures ALTITUDE from the base: give BASE, or choose TERRAIN_MODE row or follow.</source>
      <translation>TERRAIN_MODE flat mede ALTITUDE a partir da base: forneça BASE, ou escolha TERRAIN_MODE row ou follow.</translation>
    </message>
    <message>
      <source>Terrain ({mode}): the base's ground at {base:.1f} m above sea level; the rows and the photo spacing are laid out for the least height above the ground under the photos, {layout:.1f} m (ALTITUDE {altitude:g} m); the UAV flies {low:.1f} to {high:.1f} m above the ground right under it.</source>
      <translation>Terreno ({mode}): o solo da base a {base:.1f} m acima do nível do mar; as faixas e o espaçamento das fotos são dispostos para a menor altura acima do solo sob as fotos, {layout:.1f} m (ALTITUDE {altitude:g} m); o VANT voa de {low:.1f} a {high:.1f} m acima do solo logo abaixo dele.</translation>
    </message>
    <message>
      <source>The DEM ({name}) does not cover the area: give a DEM of the area and its surroundings.</source>
      <translation>O DEM ({name}) não cobre a área: forneça um DEM da área e de seus arredores.</translation>
    </message>
    <message>
      <source>The DEM is read with cells of {x:g} × {y:g} (its own units) around the area, coarser than its own: clip it to the area for its full detail.</source>
      <translation>O DEM é lido com células de {x:g} × {y:g} (nas suas unidades) ao redor da área, mais grossas que as suas: recorte-o para a área para ter todo o seu detalhe.</translation>
    </message>
    <message>
      <source>The DEM ({name}) could not be read.</source>
      <translation>Não foi possível ler o DEM ({name}).</translation>
    </message>
    <message>
      <source>The DEM ({name}) has no valid CRS: assign it its CRS (Layer Properties ▸ Source) or reproject it.</source>
      <translation>O DEM ({name}) não tem SRC válido: atribua o seu SRC (Propriedades da camada ▸ Fonte) ou reprojete-o.</translation>
    </message>
    <message>
      <source>Ground sample distance from {finest:.2f} to {coarsest:.2f} cm/px over the terrain.</source>
      <translation>Distância de amostragem no solo de {finest:.2f} a {coarsest:.2f} cm/px sobre o terreno.</translation>
    </message>
    <message>
      <source>Least height above the ground in flight (off the take-off and landing): {least:.1f} m (MIN_CLEARANCE {clearance:g} m).</source>
      <translation>Menor altura acima do solo em voo (fora da decolagem e do pouso): {least:.1f} m (MIN_CLEARANCE {clearance:g} m).</translation>
    </message>
    <message>
      <source>TERRAIN_MODE {mode} needs the ground's elevation: give a DEM, or choose TERRAIN_MODE flat.</source>
      <translation>TERRAIN_MODE {mode} precisa da elevação do solo: forneça um DEM, ou escolha TERRAIN_MODE flat.</translation>
    </message>
    <message>
      <source>The DEM ({name}) has no elevation at the base: give a DEM that covers BASE too.</source>
      <translation>O DEM ({name}) não tem elevação na base: forneça um DEM que cubra a BASE também.</translation>
    </message>
    <message>
      <source>UAV {k} flies up to {excess:.1f} m higher than its altitude above the ground over rows steeper than it can climb or descend at its speed (eq. 42).</source>
      <translation>O VANT {k} voa até {excess:.1f} m acima da sua altura sobre o solo nas faixas mais íngremes do que ele consegue subir ou descer na sua velocidade (eq. 42).</translation>
    </message>
  </context>
</TS>