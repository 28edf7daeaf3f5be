<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
    <context>
        <name>wltcl::ui::CloudView</name>
        <message>
            <location filename="../ui/src/view/cloud_view.cpp" line="34" />
            <source>3-D view unavailable: this display has no OpenGL.
Scanning, locating and results work as usual.</source>
            <translation>三维视图不可用：此显示器不支持 OpenGL。
扫描、定位和结果照常工作。</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::MainWindow</name>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="28" />
            <source>WLTCL truck compartment localisation</source>
            <translation>WLTCL 货车车厢定位</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="36" />
            <source>Cancel</source>
            <translation>取消</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="46" />
            <source>Ready. Open a cloud to view it.</source>
            <translation>就绪。请打开点云进行查看。</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="58" />
            <source>&amp;Open cloud...</source>
            <translation>打开点云(&amp;O)...</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="60" />
            <source>Open a PCD or PLY point cloud</source>
            <translation>打开 PCD 或 PLY 点云</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="63" />
            <source>&amp;Locate truck</source>
            <translation>定位货车(&amp;L)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="67" />
            <source>&amp;Quit</source>
            <translation>退出(&amp;Q)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="71" />
            <source>&amp;About WLTCL</source>
            <translation>关于 WLTCL(&amp;A)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="74" />
            <source>&amp;File</source>
            <translation>文件(&amp;F)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="78" />
            <source>&amp;Truck</source>
            <translation>货车(&amp;T)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="80" />
            <source>&amp;Help</source>
            <translation>帮助(&amp;H)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="83" />
            <source>Main</source>
            <translation>主工具栏</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="92" />
            <source>Log</source>
            <translation>日志</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="106" />
            <source>Find the compartment's 8 corners in the loaded cloud (F5)</source>
            <translation>在已加载的点云中查找车厢的 8 个角点 (F5)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="116" />
            <source>Open cloud</source>
            <translation>打开点云</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="117" />
            <source>Point clouds (*.pcd *.ply)</source>
            <translation>点云 (*.pcd *.ply)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="127" />
            <source>Cannot open cloud</source>
            <translation>无法打开点云</translation>
        </message>
        <message numerus="yes">
            <location filename="../ui/src/window/main_window.cpp" line="132" />
            <source>%1: %n points</source>
            <translation>
                <numerusform>%1：%n 个点</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <location filename="../ui/src/window/main_window.cpp" line="146" />
            <source>Locating the compartment in %n points</source>
            <translation>
                <numerusform>正在 %n 个点中定位车厢</numerusform>
            </translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="166" />
            <source>Cancel requested</source>
            <translation>已请求取消</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="175" />
            <source>Locate cancelled</source>
            <translation>定位已取消</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="178" />
            <source>Cannot locate</source>
            <translation>无法定位</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="186" />
            <source>Located in %1 ms</source>
            <translation>定位完成，用时 %1 毫秒</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="187" />
            <source>No compartment found: %1</source>
            <translation>未找到车厢：%1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="203" />
            <source>About WLTCL</source>
            <translation>关于 WLTCL</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" line="204" />
            <source>WLTCL %1
Locates fenced truck compartments with a rotating 2-D LiDAR.</source>
            <translation>WLTCL %1
使用旋转二维激光雷达定位栏板货车车厢。</translation>
        </message>
        <message>
            <source>History: %1</source>
            <translation>历史记录：%1</translation>
        </message>
        <message>
            <source>&amp;Save cloud...</source>
            <translation>保存点云(&amp;S)...</translation>
        </message>
        <message>
            <source>&amp;View</source>
            <translation>视图(&amp;V)</translation>
        </message>
        <message>
            <source>&amp;Top</source>
            <translation>俯视(&amp;T)</translation>
        </message>
        <message>
            <source>&amp;Side</source>
            <translation>侧视(&amp;S)</translation>
        </message>
        <message>
            <source>&amp;Front</source>
            <translation>前视(&amp;F)</translation>
        </message>
        <message>
            <source>&amp;Isometric</source>
            <translation>等轴测(&amp;I)</translation>
        </message>
        <message>
            <source>&amp;Reset camera</source>
            <translation>重置相机(&amp;R)</translation>
        </message>
        <message>
            <source>&amp;Larger points</source>
            <translation>放大点(&amp;L)</translation>
        </message>
        <message>
            <source>S&amp;maller points</source>
            <translation>缩小点(&amp;M)</translation>
        </message>
        <message>
            <source>Save the loaded cloud as PCD</source>
            <translation>将已加载的点云保存为 PCD</translation>
        </message>
        <message>
            <source>Open or scan a cloud first</source>
            <translation>请先打开或扫描点云</translation>
        </message>
        <message>
            <source>Save cloud</source>
            <translation>保存点云</translation>
        </message>
        <message>
            <source>PCD (*.pcd)</source>
            <translation>PCD (*.pcd)</translation>
        </message>
        <message>
            <source>Cannot save cloud</source>
            <translation>无法保存点云</translation>
        </message>
        <message>
            <source>Saved %1</source>
            <translation>已保存 %1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" />
            <source>PLC lost: %1</source>
            <translation>PLC 连接丢失：%1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" />
            <source>Connected to %1</source>
            <translation>已连接到 %1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/main_window.cpp" />
            <source>Cannot start the simulated PLC: %1</source>
            <translation>无法启动模拟 PLC：%1</translation>
        </message>
        <message>
            <source>Sweep: %1</source>
            <translation>扫描：%1</translation>
        </message>
        <message>
            <source>Sweep: %1 (%2)</source>
            <translation>扫描：%1（%2）</translation>
        </message>
        <message>
            <source>S&amp;can</source>
            <translation>扫描(&amp;C)</translation>
        </message>
        <message>
            <source>A job is running</source>
            <translation>有任务正在运行</translation>
        </message>
        <message>
            <source>Sweep the platform and show the scene (F6)</source>
            <translation>转动平台扫描并显示场景（F6）</translation>
        </message>
        <message>
            <source>Scan, find the compartment's 8 corners and send them to the robot (F5)</source>
            <translation>扫描、找出车厢的 8 个角点并发送给机器人（F5）</translation>
        </message>
        <message>
            <source>Open a vehicle cloud, or connect devices with a site: %1</source>
            <translation>请打开车辆点云，或连接设备并设置场地：%1</translation>
        </message>
        <message>
            <source>Locate truck: scanning with %1</source>
            <translation>定位货车：正在用 %1 扫描</translation>
        </message>
        <message>
            <source>Simulated loading bay %1 started; its site was commissioned from a sweep of the cleared bay</source>
            <translation>模拟装车位 %1 已启动；其场地由清空后的装车位扫描标定</translation>
        </message>
        <message>
            <source>Cannot load site</source>
            <translation>无法加载场地</translation>
        </message>
        <message>
            <source>Site %1 loaded</source>
            <translation>已加载场地 %1</translation>
        </message>
        <message>
            <source>Scanning with %1</source>
            <translation>正在用 %1 扫描</translation>
        </message>
        <message>
            <source>Devices not ready after 15 s: %1</source>
            <translation>15 秒后设备仍未就绪：%1</translation>
        </message>
        <message>
            <source>Cannot keep the scan: %1</source>
            <translation>无法保存扫描：%1</translation>
        </message>
        <message>
            <source>Scan cancelled</source>
            <translation>扫描已取消</translation>
        </message>
        <message>
            <source>Scan failed: %1</source>
            <translation>扫描失败：%1</translation>
        </message>
        <message>
            <source>The robot was sent "no result"</source>
            <translation>已向机器人发送“无结果”</translation>
        </message>
        <message>
            <source>Scan failed</source>
            <translation>扫描失败</translation>
        </message>
        <message numerus="yes">
            <source>Scan done: %n points</source>
            <translation>
                <numerusform>扫描完成：%n 个点</numerusform>
            </translation>
        </message>
        <message>
            <source>The result could not be written to the PLC</source>
            <translation>结果无法写入 PLC</translation>
        </message>
        <message>
            <source>Corners sent to the robot (scan %1)</source>
            <translation>角点已发送给机器人（扫描 %1）</translation>
        </message>
        <message>
            <source>Locate in &amp;opened cloud</source>
            <translation>在已打开的点云中定位(&amp;O)</translation>
        </message>
        <message>
            <source>S&amp;ettings...</source>
            <translation>设置(&amp;E)...</translation>
        </message>
        <message>
            <source>Devices, site file, sweep, result destination, language</source>
            <translation>设备、场地文件、扫描、结果目的地、语言</translation>
        </message>
        <message>
            <source>Find the corners in the cloud on screen, without a new scan (Ctrl+L)</source>
            <translation>在屏幕上的点云中查找角点，不重新扫描（Ctrl+L）</translation>
        </message>
        <message>
            <source>Results are served on %1:%2 (Modbus TCP)</source>
            <translation>结果由 %1:%2 提供（Modbus TCP）</translation>
        </message>
        <message>
            <source>The language changes at the next start</source>
            <translation>语言将在下次启动时更改</translation>
        </message>
        <message>
            <source>Site set-&amp;up...</source>
            <translation>场地设置(&amp;U)...</translation>
        </message>
        <message>
            <source>Pick the four reflective boards in a sweep of the empty bay and save the site file</source>
            <translation>在空装车位的扫描中选取四块反光板并保存场地文件</translation>
        </message>
        <message>
            <source>S&amp;ite</source>
            <translation>场地(&amp;I)</translation>
        </message>
        <message>
            <source>Site saved to %1</source>
            <translation>场地已保存到 %1</translation>
        </message>
        <message>
            <source>Colour by &amp;height</source>
            <translation>按高度着色(&amp;H)</translation>
        </message>
        <message>
            <source>Colour by &amp;intensity</source>
            <translation>按强度着色(&amp;I)</translation>
        </message>
        <message>
            <source>Colour by &amp;plane</source>
            <translation>按平面着色(&amp;P)</translation>
        </message>
        <message>
            <source>&amp;Automatic intensity range</source>
            <translation>自动强度范围(&amp;A)</translation>
        </message>
        <message>
            <source>&amp;Fixed intensity range...</source>
            <translation>固定强度范围(&amp;F)...</translation>
        </message>
        <message>
            <source>Fixed intensity range</source>
            <translation>固定强度范围</translation>
        </message>
        <message>
            <source>Lowest RSSI</source>
            <translation>最低 RSSI</translation>
        </message>
        <message>
            <source>Highest RSSI</source>
            <translation>最高 RSSI</translation>
        </message>
        <message>
            <source>&amp;Calibration wizard...</source>
            <translation>标定向导(&amp;C)...</translation>
        </message>
        <message>
            <source>Calibrate the LiDAR's mounting on the platform from sweeps of boards</source>
            <translation>用标定板扫描标定激光雷达在平台上的安装参数</translation>
        </message>
        <message>
            <source>Calibration %1 in use</source>
            <translation>正在使用标定 %1</translation>
        </message>
        <message>
            <source>Calibration: %1</source>
            <translation>标定：%1</translation>
        </message>
        <message>
            <source>Calibration saved to %1</source>
            <translation>标定已保存到 %1</translation>
        </message>
        <message>
            <source>homing</source>
            <translation>回零中</translation>
        </message>
        <message>
            <source>sweeping</source>
            <translation>扫描中</translation>
        </message>
        <message>
            <source>assembling</source>
            <translation>拼接点云中</translation>
        </message>
        <message>
            <source>done</source>
            <translation>完成</translation>
        </message>
        <message>
            <source>fault</source>
            <translation>故障</translation>
        </message>
        <message>
            <source>cancelled</source>
            <translation>已取消</translation>
        </message>
        <message>
            <source>&amp;History</source>
            <translation>历史(&amp;H)</translation>
        </message>
        <message>
            <source>Show the runs of this station (Ctrl+H)</source>
            <translation>显示本工位的运行记录（Ctrl+H）</translation>
        </message>
        <message>
            <source>The platform did not turn steadily: %1 of %2 lines were taken off its cruise speed and left out. Check the drive's speed control.</source>
            <translation>平台转动不平稳：%2 条扫描线中有 %1 条偏离巡航速度，已被舍弃。请检查驱动器的速度控制。</translation>
        </message>
        <message numerus="yes">
            <source>Scan %1: %n points from %2 lines (%3 off cruise speed, left out), cloud ready %4 ms after the last line</source>
            <translation>
                <numerusform>扫描 %1：%n 个点，来自 %2 条扫描线（%3 条偏离巡航速度，已舍弃），最后一行后 %4 毫秒点云就绪</numerusform>
            </translation>
        </message>
            <message>
            <source>Sweep %1-%2 deg at %3 deg/s, the angles that see the parking area; %4 s from press to result</source>
            <translation>扫描 %1-%2 度，%3 度/秒，仅覆盖能看到停车区的角度；从按下到结果 %4 秒</translation>
        </message>
        <message>
            <source>Sweep %1-%2 deg at %3 deg/s; %4 s from press to result</source>
            <translation>扫描 %1-%2 度，%3 度/秒；从按下到结果 %4 秒</translation>
        </message>
        <message>
            <source>Plan from the site: %1</source>
            <translation>按场地规划：%1</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::ResultDock</name>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="17" />
            <source>Result</source>
            <translation>结果</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="21" />
            <location filename="../ui/src/window/result_dock.cpp" line="49" />
            <source>No result yet. Press Locate truck.</source>
            <translation>尚无结果。请按“定位货车”。</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="25" />
            <source>Corner</source>
            <translation>角点</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="25" />
            <source>x (mm)</source>
            <translation>x (毫米)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="25" />
            <source>y (mm)</source>
            <translation>y (毫米)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="25" />
            <source>z (mm)</source>
            <translation>z (毫米)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="29" />
            <source>Copy corners</source>
            <translation>复制角点</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="30" />
            <source>Export JSON...</source>
            <translation>导出 JSON...</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="35" />
            <source>Export result</source>
            <translation>导出结果</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="35" />
            <source>JSON (*.json)</source>
            <translation>JSON (*.json)</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="61" />
            <source>No compartment found: %1</source>
            <translation>未找到车厢：%1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="66" />
            <source>Located a %1 truck in %2 ms (quality %3).</source>
            <translation>已定位 %1 货车，用时 %2 毫秒（质量 %3）。</translation>
        </message>
        <message>
            <location filename="../ui/src/window/result_dock.cpp" line="77" />
            <source>Loadable region %1 x %2 x %3 m, %4 m³, yaw %5°</source>
            <translation>可装载区域 %1 × %2 × %3 米，%4 立方米，偏航 %5°</translation>
        </message>
        <message>
            <source>Export CSV...</source>
            <translation>导出 CSV...</translation>
        </message>
        <message>
            <source>Export corners</source>
            <translation>导出角点</translation>
        </message>
        <message>
            <source>CSV (*.csv)</source>
            <translation>CSV (*.csv)</translation>
        </message>
        <message>
            <source>x (m)</source>
            <translation>x（米）</translation>
        </message>
        <message>
            <source>y (m)</source>
            <translation>y（米）</translation>
        </message>
        <message>
            <source>z (m)</source>
            <translation>z（米）</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::HistoryDock</name>
        <message>
            <source>History</source>
            <translation>历史记录</translation>
        </message>
        <message>
            <source>Filter by reason, site or file</source>
            <translation>按原因、站点或文件筛选</translation>
        </message>
        <message>
            <source>Time</source>
            <translation>时间</translation>
        </message>
        <message>
            <source>Result</source>
            <translation>结果</translation>
        </message>
        <message>
            <source>Duration (ms)</source>
            <translation>耗时 (毫秒)</translation>
        </message>
        <message>
            <source>Cloud</source>
            <translation>点云</translation>
        </message>
        <message>
            <source>History unavailable: %1</source>
            <translation>历史记录不可用：%1</translation>
        </message>
        <message>
            <source>located</source>
            <translation>已定位</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::DeviceStatusDock</name>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Devices</source>
            <translation>设备</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>No PLC configured</source>
            <translation>未配置 PLC</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>PLC</source>
            <translation>PLC</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Platform angle</source>
            <translation>平台角度</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>State</source>
            <translation>状态</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Connecting to %1...</source>
            <translation>正在连接 %1...</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Connected to %1</source>
            <translation>已连接到 %1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>%1°</source>
            <translation>%1°</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Emergency stop pressed</source>
            <translation>急停已按下</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Fault, code %1: reset it at the PLC</source>
            <translation>故障，代码 %1：请在 PLC 处复位</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>The PLC lost this PC's heartbeat; reset the fault</source>
            <translation>PLC 丢失了本机心跳；请复位故障</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Sweeping</source>
            <translation>正在扫描</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Moving</source>
            <translation>正在运动</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Drive disabled</source>
            <translation>驱动未使能</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Not homed</source>
            <translation>未回零</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Ready for a scan</source>
            <translation>可以扫描</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>PLC lost: %1</source>
            <translation>PLC 连接丢失：%1</translation>
        </message>
        <message>
            <location filename="../ui/src/window/device_status_dock.cpp" />
            <source>Unknown: the platform state cannot be read</source>
            <translation>未知：无法读取平台状态</translation>
        </message>
        <message>
            <source>PLC heartbeat</source>
            <translation>PLC 心跳</translation>
        </message>
        <message>
            <source>No LiDAR configured</source>
            <translation>未配置激光雷达</translation>
        </message>
        <message>
            <source>LiDAR</source>
            <translation>激光雷达</translation>
        </message>
        <message>
            <source>idle</source>
            <translation>空闲</translation>
        </message>
        <message>
            <source>Sweep</source>
            <translation>扫描</translation>
        </message>
        <message>
            <source>none</source>
            <translation>无</translation>
        </message>
        <message>
            <source>Last fault</source>
            <translation>最近故障</translation>
        </message>
        <message>
            <source>%1 ms ago</source>
            <translation>%1 毫秒前</translation>
        </message>
        <message>
            <source>Silent (no packets for more than 1 s); %1 lost, %2 malformed</source>
            <translation>静默（超过 1 秒无数据包）；丢失 %1，格式错误 %2</translation>
        </message>
        <message>
            <source>%1 packets/s; %2 lost, %3 malformed</source>
            <translation>%1 包/秒；丢失 %2，格式错误 %3</translation>
        </message>
        <message>
            <source>drive fault, code %1</source>
            <translation>驱动器故障，代码 %1</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::DeviceSession</name>
        <message>
            <source>LiDAR receiver: %1</source>
            <translation>激光雷达接收器：%1</translation>
        </message>
        <message>
            <source>Simulated site: %1</source>
            <translation>模拟场地：%1</translation>
        </message>
        <message>
            <source>simulated bay %1 (PLC %2)</source>
            <translation>模拟装车位 %1（PLC %2）</translation>
        </message>
        <message>
            <source>No devices connected: start with a PLC address or the simulated bay</source>
            <translation>未连接设备：请以 PLC 地址或模拟装车位启动</translation>
        </message>
        <message>
            <source>A scan is running</source>
            <translation>正在扫描</translation>
        </message>
        <message>
            <source>No LiDAR receiver</source>
            <translation>没有激光雷达接收器</translation>
        </message>
        <message>
            <source>The PLC at %1 is not connected</source>
            <translation>%1 的 PLC 未连接</translation>
        </message>
        <message>
            <source>No site set up: load a site file first</source>
            <translation>尚未设置场地：请先加载场地文件</translation>
        </message>
        <message>
            <source>Result server %1:%2: %3</source>
            <translation>结果服务器 %1:%2：%3</translation>
        </message>
            <message>
            <source>Board detail sweep: %1 windows, %2 deg in %3 s, %4 points</source>
            <translation>反光板细扫：%1 个角度窗口，%2 度，用时 %3 秒，%4 个点</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::AppSettings</name>
        <message>
            <source>The PLC address must be an IPv4 address with an optional port, e.g. 192.168.0.10:502</source>
            <translation>PLC 地址必须是 IPv4 地址，可带端口，例如 192.168.0.10:502</translation>
        </message>
        <message>
            <source>The sweep must end above its start angle</source>
            <translation>扫描终止角必须大于起始角</translation>
        </message>
        <message>
            <source>The sweep speed must be above 0</source>
            <translation>扫描速度必须大于 0</translation>
        </message>
        <message>
            <source>The Locate truck sweep must be fine, fast or fixed, not &apos;%1&apos;</source>
            <translation>定位扫描方式必须是精细、快速或固定，而不是“%1”</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::SettingsDialog</name>
        <message>
            <source>Settings</source>
            <translation>设置</translation>
        </message>
        <message>
            <source>Language (at the next start)</source>
            <translation>语言（下次启动生效）</translation>
        </message>
        <message>
            <source>Devices</source>
            <translation>设备</translation>
        </message>
        <message>
            <source>Simulated loading bay (no hardware)</source>
            <translation>模拟装车位（无需硬件）</translation>
        </message>
        <message>
            <source>LiDAR and platform PLC on the network</source>
            <translation>网络上的激光雷达和平台 PLC</translation>
        </message>
        <message>
            <source>None (open clouds only)</source>
            <translation>无（仅打开点云）</translation>
        </message>
        <message>
            <source>PLC address</source>
            <translation>PLC 地址</translation>
        </message>
        <message>
            <source>LiDAR UDP port</source>
            <translation>激光雷达 UDP 端口</translation>
        </message>
        <message>
            <source>Simulated truck</source>
            <translation>模拟货车</translation>
        </message>
        <message>
            <source>Browse...</source>
            <translation>浏览...</translation>
        </message>
        <message>
            <source>Site file</source>
            <translation>场地文件</translation>
        </message>
        <message>
            <source>Sweep (real devices)</source>
            <translation>扫描（真实设备）</translation>
        </message>
        <message>
            <source>Start angle</source>
            <translation>起始角</translation>
        </message>
        <message>
            <source>End angle</source>
            <translation>终止角</translation>
        </message>
        <message>
            <source>Speed</source>
            <translation>速度</translation>
        </message>
        <message>
            <source>Fine: 6 cm between scan lines at the parking area&apos;s far corner</source>
            <translation>精细：停车区最远角处扫描线间距 6 厘米</translation>
        </message>
        <message>
            <source>Fast: 8 cm, quicker; about one truck in ten is withheld instead</source>
            <translation>快速：8 厘米，更快；约十分之一的车辆改为保留不交付</translation>
        </message>
        <message>
            <source>Fixed: always the speed above</source>
            <translation>固定：始终使用上面的速度</translation>
        </message>
        <message>
            <source>With a site, Locate truck sweeps only the angles that see the parking area, at the fastest speed that keeps this spacing (docs/benchmarks.md, line spacing).</source>
            <translation>有场地时，定位卡车只扫描能看到停车区的角度，并以保持此间距的最快速度扫描（docs/benchmarks.md，扫描线间距）。</translation>
        </message>
        <message>
            <source>Locate truck sweep</source>
            <translation>定位扫描</translation>
        </message>
        <message>
            <source>Results for the robot</source>
            <translation>发给机器人的结果</translation>
        </message>
        <message>
            <source>Write into the PLC's result block</source>
            <translation>写入 PLC 的结果块</translation>
        </message>
        <message>
            <source>Serve on our own Modbus TCP server</source>
            <translation>由本机 Modbus TCP 服务器提供</translation>
        </message>
        <message>
            <source>Destination</source>
            <translation>目的地</translation>
        </message>
        <message>
            <source>Server address</source>
            <translation>服务器地址</translation>
        </message>
        <message>
            <source>Server port</source>
            <translation>服务器端口</translation>
        </message>
        <message>
            <source>Site files (*.json)</source>
            <translation>场地文件 (*.json)</translation>
        </message>
        <message>
            <source>millimetres</source>
            <translation>毫米</translation>
        </message>
        <message>
            <source>metres</source>
            <translation>米</translation>
        </message>
        <message>
            <source>Corners shown in</source>
            <translation>角点显示单位</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::SiteSetupDialog</name>
        <message>
            <source>Site set-up</source>
            <translation>场地设置</translation>
        </message>
        <message>
            <source>Choose a board, then drag a rectangle around it in the view. P1 is the origin, P2 lies along the parking area's length, P3 at the far corner, P4 along its width.</source>
            <translation>选择一块反光板，然后在视图中围绕它拖出矩形。P1 为原点，P2 位于停车区长度方向，P3 位于对角，P4 位于宽度方向。</translation>
        </message>
        <message>
            <source>P1 (origin)</source>
            <translation>P1（原点）</translation>
        </message>
        <message>
            <source>P2 (along the length)</source>
            <translation>P2（长度方向）</translation>
        </message>
        <message>
            <source>P3 (far corner)</source>
            <translation>P3（对角）</translation>
        </message>
        <message>
            <source>P4 (along the width)</source>
            <translation>P4（宽度方向）</translation>
        </message>
        <message>
            <source>Points</source>
            <translation>点数</translation>
        </message>
        <message>
            <source>Centre (m)</source>
            <translation>中心（米）</translation>
        </message>
        <message>
            <source>Residual (mm)</source>
            <translation>残差（毫米）</translation>
        </message>
        <message>
            <source>σ (mm)</source>
            <translation>σ（毫米）</translation>
        </message>
        <message>
            <source>How sure the board's centre is: the RMS of its error from the fit. Above 10 mm, sweep the board in detail or move it nearer the scanner.</source>
            <translation>反光板中心的可信程度：拟合给出的中心误差均方根。超过 10 毫米时，请对该反光板做细扫，或将其移近扫描仪。</translation>
        </message>
        <message>
            <source>The diagonals differ by %1 mm; the boards' σ and the layout allow %2 mm.</source>
            <translation>两条对角线相差 %1 毫米；反光板的 σ 与布置容差允许 %2 毫米。</translation>
        </message>
        <message>
            <source>Status</source>
            <translation>状态</translation>
        </message>
        <message>
            <source>automatic</source>
            <translation>自动</translation>
        </message>
        <message>
            <source>Board intensity threshold</source>
            <translation>反光板强度阈值</translation>
        </message>
        <message>
            <source>Crop floor above the ground</source>
            <translation>裁剪下限（离地）</translation>
        </message>
        <message>
            <source>Crop ceiling</source>
            <translation>裁剪上限</translation>
        </message>
        <message>
            <source>Open scene...</source>
            <translation>打开场景...</translation>
        </message>
        <message>
            <source>Save site...</source>
            <translation>保存场地...</translation>
        </message>
        <message>
            <source>Close</source>
            <translation>关闭</translation>
        </message>
        <message>
            <source>Scene sweep of the bay</source>
            <translation>装车位场景扫描</translation>
        </message>
        <message>
            <source>Point clouds (*.pcd *.ply)</source>
            <translation>点云 (*.pcd *.ply)</translation>
        </message>
        <message>
            <source>not selected</source>
            <translation>未选择</translation>
        </message>
        <message>
            <source>fitted</source>
            <translation>已拟合</translation>
        </message>
        <message>
            <source>Write the site file</source>
            <translation>写入场地文件</translation>
        </message>
        <message>
            <source>All four boards must fit first</source>
            <translation>四块反光板都须先拟合成功</translation>
        </message>
        <message>
            <source>Select all four boards to build the world frame.</source>
            <translation>选择全部四块反光板以建立世界坐标系。</translation>
        </message>
        <message>
            <source>Parking area %1 x %2 m; diagonals %3 / %4 m; corner angles %5°, %6°, %7°, %8°; boards off their plane by %9 mm (RMS).</source>
            <translation>停车区 %1 x %2 米；对角线 %3 / %4 米；角度 %5°、%6°、%7°、%8°；反光板偏离平面 %9 毫米（均方根）。</translation>
        </message>
        <message>
            <source>Save site</source>
            <translation>保存场地</translation>
        </message>
        <message>
            <source>Site files (*.json)</source>
            <translation>场地文件 (*.json)</translation>
        </message>
        <message>
            <source>Limit the selection's depth to</source>
            <translation>将选择深度限制为</translation>
        </message>
        <message>
            <source> m from the camera</source>
            <translation> 米（距相机）</translation>
        </message>
            <message>
            <source>Sweep boards in detail</source>
            <translation>细扫反光板</translation>
        </message>
        <message>
            <source>Sweep slowly, with the LiDAR at its finest resolution, across the selected boards only, and add the points: for far or sparse boards</source>
            <translation>以激光雷达最高分辨率、仅对所选反光板慢速扫描并叠加点云：用于远处或点稀少的反光板</translation>
        </message>
        <message>
            <source>Board detail sweep failed: %1</source>
            <translation>反光板细扫失败：%1</translation>
        </message>
        <message>
            <source>Sweeping the boards in detail...</source>
            <translation>正在细扫反光板……</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::CalibrationWizard</name>
        <message>
            <source>LiDAR calibration</source>
            <translation>激光雷达标定</translation>
        </message>
        <message>
            <source>Warm-up</source>
            <translation>预热</translation>
        </message>
        <message>
            <source>The LiDAR's ranges drift for about an hour after it is switched on. Calibrate only after it has been running for at least an hour, or the calibration will carry the drift.</source>
            <translation>激光雷达开机后约一小时内测距会漂移。请在其运行至少一小时后再标定，否则标定结果会带入漂移。</translation>
        </message>
        <message>
            <source>The LiDAR has been running for at least an hour</source>
            <translation>激光雷达已运行至少一小时</translation>
        </message>
        <message>
            <source>Board sweeps</source>
            <translation>标定板扫描</translation>
        </message>
        <message>
            <source>Stand flat boards (about 1 x 1 m) around the platform at 1.5-3 m, facing it, tilted differently, then record full 360° sweeps: wltcl-cli scan --start 0 --end 360 --raw-out SWEEP.wraw. Several boards per sweep, one or more sweeps.</source>
            <translation>在平台周围 1.5-3 米处立起平板（约 1 x 1 米），朝向平台、倾角各异，然后记录完整的 360° 扫描：wltcl-cli scan --start 0 --end 360 --raw-out SWEEP.wraw。每次扫描可含多块板，可记录一次或多次。</translation>
        </message>
        <message>
            <source>Add raw sweeps...</source>
            <translation>添加原始扫描...</translation>
        </message>
        <message>
            <source>Raw sweeps</source>
            <translation>原始扫描</translation>
        </message>
        <message>
            <source>Raw sweeps (*.wraw)</source>
            <translation>原始扫描 (*.wraw)</translation>
        </message>
        <message>
            <source>Boards</source>
            <translation>标定板</translation>
        </message>
        <message>
            <source>Find the boards automatically, or drag a rectangle around each board in the view.</source>
            <translation>自动查找标定板，或在视图中围绕每块板拖出矩形。</translation>
        </message>
        <message>
            <source>Find boards automatically</source>
            <translation>自动查找标定板</translation>
        </message>
        <message>
            <source>Clear boards</source>
            <translation>清除标定板</translation>
        </message>
        <message>
            <source>Solve</source>
            <translation>求解</translation>
        </message>
        <message>
            <source>Report</source>
            <translation>报告</translation>
        </message>
        <message>
            <source>Before: the two half-sweeps (dark, bright) lie apart</source>
            <translation>标定前：两个半程扫描（暗、亮）互相错开</translation>
        </message>
        <message>
            <source>After: they coincide</source>
            <translation>标定后：二者重合</translation>
        </message>
        <message>
            <source>Save to (the previous file is kept as .previous)</source>
            <translation>保存到（原文件保留为 .previous）</translation>
        </message>
        <message numerus="yes">
            <source>%1: %n samples</source>
            <translation>
                <numerusform>%1：%n 个采样</numerusform>
            </translation>
        </message>
        <message>
            <source>Refused: %1</source>
            <translation>已拒绝：%1</translation>
        </message>
        <message numerus="yes">
            <source>%n boards</source>
            <translation>
                <numerusform>%n 块标定板</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Solving for the mounting with %n boards...</source>
            <translation>
                <numerusform>正在用 %n 块标定板求解安装参数...</numerusform>
            </translation>
        </message>
        <message>
            <source>The solve failed: %1</source>
            <translation>求解失败：%1</translation>
        </message>
        <message numerus="yes">
            <source>Solved in %n iterations. Next shows the report.</source>
            <translation>
                <numerusform>经 %n 次迭代求解完成。下一步显示报告。</numerusform>
            </translation>
        </message>
        <message>
            <source>not claimed</source>
            <translation>不提供</translation>
        </message>
        <message>
            <source>w_x %1° (± %2), w_z %3° (± %4), t_x %5 mm (± %6), t_z %7 mm (± %8); w_y %9° and t_y %10 mm held.</source>
            <translation>w_x %1°（± %2），w_z %3°（± %4），t_x %5 毫米（± %6），t_z %7 毫米（± %8）；w_y %9° 与 t_y %10 毫米保持不变。</translation>
        </message>
        <message>
            <source>Board flatness RMS %1 mm before, %2 mm after; half-sweep overlap %3 mm before, %4 mm after.</source>
            <translation>标定板平面度均方根：标定前 %1 毫米，标定后 %2 毫米；半程扫描重合误差：标定前 %3 毫米，标定后 %4 毫米。</translation>
        </message>
        <message>
            <source>Planarity only: the sweeps do not determine every parameter.</source>
            <translation>仅平面度模式：这些扫描不足以确定全部参数。</translation>
        </message>
        <message>
            <source>Cannot save: %1</source>
            <translation>无法保存：%1</translation>
        </message>
        <message>
            <source>Record a 360° sweep now</source>
            <translation>立即记录一次 360° 扫描</translation>
        </message>
        <message>
            <source>Turn the platform once with the boards in place (48 s)</source>
            <translation>在标定板就位后转动平台一周（48 秒）</translation>
        </message>
        <message>
            <source>No devices connected</source>
            <translation>未连接设备</translation>
        </message>
        <message>
            <source>recorded sweep %1</source>
            <translation>记录的扫描 %1</translation>
        </message>
        <message>
            <source>Recording failed: %1</source>
            <translation>记录失败：%1</translation>
        </message>
    </context>
    <context>
        <name>wltcl::ui::LogDock</name>
        <message>
            <source>Log</source>
            <translation>日志</translation>
        </message>
        <message>
            <source>Everything</source>
            <translation>全部</translation>
        </message>
        <message>
            <source>Warnings and errors</source>
            <translation>警告和错误</translation>
        </message>
        <message>
            <source>Errors only</source>
            <translation>仅错误</translation>
        </message>
        <message>
            <source>Filter the log</source>
            <translation>筛选日志</translation>
        </message>
        <message>
            <source>Save log...</source>
            <translation>保存日志...</translation>
        </message>
        <message>
            <source>ERROR</source>
            <translation>错误</translation>
        </message>
        <message>
            <source>WARNING</source>
            <translation>警告</translation>
        </message>
        <message>
            <source>Cannot save the log: %1</source>
            <translation>无法保存日志：%1</translation>
        </message>
        <message>
            <source>Save log</source>
            <translation>保存日志</translation>
        </message>
        <message>
            <source>Text (*.txt)</source>
            <translation>文本 (*.txt)</translation>
        </message>
    </context>
</TS>
