; Inno Setup 6 script: a Windows installer (dist\gyrosoft-VERSION-windows-setup.exe) of the folder
; that packaging\build.py makes (dist\gyrosoft\). Compile it with
;     iscc /DAppVersion=0.1.0 packaging\windows\gyrosoft.iss
; or let "python packaging\build.py --installer" do both. See packaging\README.md.
;
; It installs for the current user by default (no administrator rights; the folder under
; %LOCALAPPDATA%\Programs), or for everyone when the user chooses so in the first page. The
; Start-menu entry opens the window (gyrosoft.exe); the sub-commands are gyrosoft-cli.exe in the
; same folder.

#ifndef AppVersion
  #define AppVersion "0.1.0"
#endif

[Setup]
; The AppId identifies Gyrosoft to Windows' list of installed programs: keep it for every version,
; so that a new one replaces the old.
AppId={{17C02113-360C-453D-A321-06E852ED87EB}
AppName=Gyrosoft
AppVersion={#AppVersion}
AppVerName=Gyrosoft {#AppVersion}
AppPublisher=The Gyrosoft developers
DefaultDirName={autopf}\Gyrosoft
DefaultGroupName=Gyrosoft
DisableProgramGroupPage=yes
PrivilegesRequired=lowest
PrivilegesRequiredOverridesAllowed=dialog
ArchitecturesAllowed=x64compatible
ArchitecturesInstallIn64BitMode=x64compatible
OutputDir=..\..\dist
OutputBaseFilename=gyrosoft-{#AppVersion}-windows-setup
SetupIconFile=gyrosoft.ico
UninstallDisplayIcon={app}\gyrosoft.exe
Compression=lzma2
SolidCompression=yes
WizardStyle=modern

[Languages]
Name: "english"; MessagesFile: "compiler:Default.isl"
Name: "ukrainian"; MessagesFile: "compiler:Languages\Ukrainian.isl"
Name: "russian"; MessagesFile: "compiler:Languages\Russian.isl"

[Tasks]
Name: "desktopicon"; Description: "{cm:CreateDesktopIcon}"; GroupDescription: "{cm:AdditionalIcons}"; Flags: unchecked

[Files]
Source: "..\..\dist\gyrosoft\*"; DestDir: "{app}"; Flags: ignoreversion recursesubdirs createallsubdirs

[InstallDelete]
; A new version's folder replaces the old one's whole: no module of the old build stays behind.
Type: filesandordirs; Name: "{app}\_internal"

[Icons]
Name: "{autoprograms}\Gyrosoft"; Filename: "{app}\gyrosoft.exe"; WorkingDir: "{app}"
Name: "{autodesktop}\Gyrosoft"; Filename: "{app}\gyrosoft.exe"; WorkingDir: "{app}"; Tasks: desktopicon

[Run]
Filename: "{app}\gyrosoft.exe"; Description: "{cm:LaunchProgram,Gyrosoft}"; Flags: nowait postinstall skipifsilent
