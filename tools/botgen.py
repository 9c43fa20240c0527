#!/usr/bin/env python3
# Writes the bundled toonface bot (our own words) as AIML 2.0 files.
# usage: botgen.py [FOLDER]   (default: engine/dialog/bots/toon beside this script)
import os, sys, json
import re as _re0
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'engine', 'dialog', 'bots', 'toon')
for d in ['aiml','sets','substitutions','system']:  # (no maps: git keeps no empty folder)
    os.makedirs(os.path.join(root,d), exist_ok=True)

def esc(s): return s.replace('&','&amp;').replace('<','&lt;').replace('>','&gt;')
def mood(e, i=None):
    return '<oob><emotion%s>%s</emotion></oob>' % ('' if i is None else ' intensity="%s"' % i, e)
# Where a <star/> is not an echo of the user's words: it is read, not said.
_quiet = {'person', 'person2', 'srai', 'set', 'think'}
def person_echoes(template):
    """Every <star/> the bot says goes through <person> (issue 29): "I am angry at my boss" is
    echoed as "angry at your boss", never "angry at my boss"."""
    out, stack, pos = [], [], 0
    for m in _re0.finditer(r'<(/?)([a-z]+)([^>]*?)(/?)>', template):
        out.append(template[pos:m.start()]); pos = m.end()
        closing, name, selfclosing = m.group(1), m.group(2), m.group(4)
        tag = m.group(0)
        if name == 'star' and selfclosing and not any(t in _quiet for t in stack):
            tag = '<person>%s</person>' % tag
        elif not selfclosing:
            if closing:
                if stack and stack[-1] == name: stack.pop()
            else:
                stack.append(name)
        out.append(tag)
    out.append(template[pos:])
    return ''.join(out)
def cat(pattern, template, that=None):
    t = '<that>%s</that>' % that if that else ''
    if fitted(pattern) != pattern:
        pattern = fitted(pattern)
        _renamed.add(pattern)
    return '  <category><pattern>%s</pattern>%s<template>%s</template></category>\n' % (pattern, t, person_echoes(template))
def rnd(*items): return '<random>' + ''.join('<li>%s</li>' % i for i in items) + '</random>'
def srai(p): return '<srai>%s</srai>' % p

# The normal substitutions (issue 29): contractions with and without the apostrophe (typographic
# quotes are ASCII before these run), chat spellings and common typos, and emoji as words, so that
# one pattern catches what people type. Emoji rules have no blanks: they apply inside a word too.
contractions = {"i'm":"i am","you're":"you are","we're":"we are","they're":"they are","he's":"he is","she's":"she is",
 "it's":"it is","that's":"that is","what's":"what is","where's":"where is","who's":"who is","how's":"how is",
 "when's":"when is","why's":"why is","there's":"there is","here's":"here is","let's":"let us",
 "don't":"do not","doesn't":"does not","didn't":"did not","can't":"cannot","won't":"will not","isn't":"is not",
 "aren't":"are not","wasn't":"was not","weren't":"were not","haven't":"have not","hasn't":"has not",
 "hadn't":"had not","wouldn't":"would not","couldn't":"could not","shouldn't":"should not","mustn't":"must not",
 "ain't":"is not","i've":"i have","you've":"you have","we've":"we have","they've":"they have",
 "i'll":"i will","you'll":"you will","we'll":"we will","they'll":"they will","it'll":"it will","he'll":"he will","she'll":"she will",
 "i'd":"i would","you'd":"you would","we'd":"we would","they'd":"they would","y'all":"you all",
 "what're":"what are","who're":"who are","name's":"name is","how'd":"how did","c'mon":"come on"}
# Without the apostrophe only where the word is no other word ("ill", "were", "well", "its" is).
bare = {"im","youre","theyre","hes","shes","its","thats","whats","wheres","whos","hows","theres","heres","lets"
 ,"dont","doesnt","didnt","cant","wont","isnt","arent","wasnt","werent","havent","hasnt","wouldnt","couldnt","shouldnt","aint","ive","youve","theyve","youll","theyll","itll","youd","yall"}
chat = {"u":"you","ur":"your","r":"are","ya":"you","yu":"you","yuo":"you","pls":"please","plz":"please","pleas":"please","plese":"please",
 "thx":"thanks","thnx":"thanks","thanx":"thanks","thanq":"thank you","ty":"thank you","tysm":"thank you so much","tyvm":"thank you very much",
 "thankyou":"thank you","thank u":"thank you","wat":"what","wut":"what","wht":"what","waht":"what","whta":"what","wot":"what",
 "y":"why","hw":"how","hru":"how are you","wbu":"what about you","hbu":"how about you","wyd":"what are you doing",
 "idk":"i do not know","dunno":"do not know","idc":"i do not care","tbh":"to be honest","btw":"by the way","imo":"in my opinion",
 "gonna":"going to","wanna":"want to","gotta":"got to","gimme":"give me","lemme":"let me","kinda":"kind of","sorta":"sort of",
 "cuz":"because","coz":"because","cos":"because","bc":"because","becuase":"because","becasue":"because","beacuse":"because","becoz":"because",
 "wiht":"with","wtih":"with","wit":"with","w/":"with","hlep":"help","hepl":"help","halp":"help","homwork":"homework","homewrok":"homework","hw2":"homework",
 "teh":"the","adn":"and","nd":"and","n":"and","alot":"a lot","realy":"really","rly":"really","rlly":"really","srsly":"seriously",
 "definately":"definitely","freind":"friend","frend":"friend","freinds":"friends","frens":"friends","wierd":"weird","thier":"their",
 "tommorow":"tomorrow","tomorow":"tomorrow","tmrw":"tomorrow","tmr":"tomorrow","2moro":"tomorrow","2day":"today","2nite":"tonight","tonite":"tonight",
 "nite":"night","gn":"good night","gm":"good morning","gr8":"great","gud":"good","gd":"good","noice":"nice","luv":"love","lov":"love",
 "hapy":"happy","happpy":"happy","sadd":"sad","lonley":"lonely","lonly":"lonely","tird":"tired","tierd":"tired","angy":"angry","scraed":"scared",
 "jok":"joke","jokee":"joke","riddel":"riddle","storey":"story","naem":"name","nmae":"name","yor":"your","yr":"your",
 "sry":"sorry","srry":"sorry","soz":"sorry","np":"no problem","nvm":"never mind","ofc":"of course","k":"okay","kk":"okay","okey":"okay","oki":"okay","okie":"okay",
 "ppl":"people","bday":"birthday","b4":"before","gf":"girlfriend","bf":"boyfriend","bro":"brother","sis":"sister","mom":"mum","mommy":"mum","mummy":"mum",
 "cya":"see you","cu":"see you","l8r":"later","ttyl":"talk to you later","brb":"be right back","gtg":"got to go","g2g":"got to go",
 "hii":"hi","hiii":"hi","hiiii":"hi","heyy":"hey","heyyy":"hey","heyyyy":"hey","helo":"hello","hellooo":"hello","helloo":"hello",
 "yess":"yes","yesss":"yes","yup":"yes","ya ya":"yes","yea":"yeah","ye":"yeah","noo":"no","nooo":"no","nah":"no","mhm":"yes",
 "omg":"oh my god","omfg":"oh my god","wtf":"what","lmao":"lol","lmfao":"lol","rofl":"lol","lolol":"lol","lool":"lol",
 "hahah":"haha","hahaha":"haha","hahahaha":"haha","ahah":"haha","ahaha":"haha","hehe":"haha","hehehe":"haha","hihi":"haha","xd":"haha",
 "favourite":"favorite","fave":"favorite","fav":"favorite","colour":"color","colours":"colors","mr.":"mr","mrs.":"mrs","dr.":"dr","e.g.":"for example",
 ":)":"smiley",":-)":"smiley",":d":"haha",":-d":"haha",":(":"sadface",":-(":"sadface",";)":"winky",":p":"haha","<3":"heart",":'(":"sadface"}
# Emoji become one word each, a word people do not type otherwise, so that reductions can take it
# off a line ("I got the job 🎉") and a line of it alone gets its own answer (emoji_words below).
emoji = {"😀":"smiley","😃":"smiley","😄":"smiley","😁":"smiley","😊":"smiley","🙂":"smiley","☺":"smiley","😇":"smiley",
 "🥰":"heart","😍":"heart","😘":"heart","❤":"heart","💕":"heart","💖":"heart","💗":"heart","♥":"heart",
 "😂":"haha","🤣":"haha","😆":"haha","😅":"haha","😹":"haha",
 "😢":"sadface","😭":"sadface","☹":"sadface","🙁":"sadface","😞":"sadface","😔":"sadface","😟":"sadface","🥺":"sadface","💔":"sadface","😿":"sadface",
 "😡":"angryface","😠":"angryface","🤬":"angryface","😤":"angryface","😱":"scaredface","😨":"scaredface","😰":"scaredface","😬":"scaredface",
 "😮":"wowface","😲":"wowface","😯":"wowface","🤯":"wowface","🔥":"wowface","🤔":"hmm",
 "😴":"tiredface","🥱":"tiredface","😩":"tiredface","😫":"tiredface","🤒":"sickface","🤢":"sickface","🤮":"sickface","😷":"sickface",
 "😉":"winky","😎":"winky","👍":"thumbsup","👌":"thumbsup","💯":"thumbsup","👎":"thumbsdown","👋":"wave","🙏":"thanks",
 "🎉":"yay","🥳":"yay","🎊":"yay","✨":"","😐":"meh","😑":"meh","🙄":"meh"}
normal = []
for a, b in contractions.items():
    normal.append([' %s ' % a, ' %s ' % b])
    if a.replace("'", '') in bare:
        normal.append([' %s ' % a.replace("'", ''), ' %s ' % b])
for a, b in chat.items():
    normal.append([' %s ' % a, ' %s ' % b])
for a, b in emoji.items():
    normal.append([a, ' %s ' % b if b else ' '])
assert len(normal) < 2000 and len(set(x[0] for x in normal)) == len(normal), 'normal substitutions'

def normalised(text):
    """What the bot's normal substitutions make of a text (Substitutions::apply: one pass, the
    longest rule at each position, case aside, a rule's trailing blank left for the next)."""
    s, out, i = ' ' + text + ' ', [], 0
    low = s.lower()
    while i < len(s):
        best = None
        for n in range(min(_longest, len(s) - i), 0, -1):
            if low[i:i+n] in _rules:
                best = n; break
        if best is None:
            out.append(s[i]); i += 1; continue
        to = _rules[low[i:i+best]]
        if low[i+best-1] == ' ' and best > 1:
            out.append(to[:-1] if to.endswith(' ') else to); i += best - 1
        else:
            out.append(to); i += best
    return ' '.join(''.join(out).split())
_rules = {a.lower(): b for a, b in normal}
_longest = max(len(a) for a in _rules)
# What the user said last that the bot can come back to ("what did I just say?", "tell me more").
said = '<think><set name="said"><input/></set></think>'
_renamed = set()  # patterns written as the normalised form of another
def fitted(pattern):
    """A pattern as the input it must meet: normalised like the input (WHATS UP → WHAT IS UP), so
    that no category is written that can never match."""
    parts = _re0.split(r'(<set>[^<]*</set>|<bot [^>]*/>)', pattern)
    return ''.join(p if p.startswith('<') else normalised(p).upper() if p.strip() else p for p in parts).strip()
seen = {}
def write(name, cats):
    import re
    kept = []
    for c in cats:
        m = re.match(r'  <category><pattern>(.*?)</pattern>(?:<that>(.*?)</that>)?<template>', c)
        key = (m.group(1), m.group(2) or '*', topic_of.get(id(c), '*'))
        if key in seen and key[0] in _renamed:
            continue  # WHATS UP, written as WHAT IS UP, which is there already
        assert key not in seen, 'duplicate category %r in %s (first in %s)' % (key, name, seen[key])
        seen[key] = name
        kept.append(c)
    cats = kept
    with open(os.path.join(root,'aiml',name),'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- The toonface bot, written for toonface. GPL-3.0-or-later. -->\n<aiml version="2.0">\n')
        f.write(''.join(cats)); f.write('</aiml>\n')
    return len(cats)
total = 0
topic_of = {}

# ---------------- greetings and farewells
g = []
for p in ['HELLO','HI','HEY','HOWDY','HIYA','HI THERE','HELLO THERE','HEY THERE','GREETINGS','GOOD DAY','YO','HELLO TOONY','HI TOONY','HEY TOONY','HELLO FRIEND','HI FRIEND','HALLO','HOLA','BONJOUR','CIAO','SALUT','HELLO AGAIN','HI AGAIN','WHATS UP','WHAT IS UP','SUP','HEY YOU','HELLO YOU','GOOD TO SEE YOU','NICE TO SEE YOU']:
    g.append(cat(p, srai('TOONYGREETING')))
for p in ['GOOD MORNING','MORNING']: g.append(cat(p, 'Good morning! ' + srai('TOONYGREETING')))
for p in ['GOOD AFTERNOON']: g.append(cat(p, 'Good afternoon! ' + srai('TOONYGREETING')))
for p in ['GOOD EVENING','EVENING']: g.append(cat(p, 'Good evening! ' + srai('TOONYGREETING')))
g.append(cat('HELLO *', srai('HELLO') ))
g.append(cat('HI *', srai('HI')))
g.append(cat('TOONYGREETING', '<condition name="name"><li value="unknown">' + rnd('Hello! I am Toony, a cartoon face. If you like, tell me your name, and I will remember it.', 'Hi there! I am Toony. Tell me about your day, or ask me what I can do.', 'Hey! Nice to see a new face. I am Toony. You can say call me ... and I will remember.') + '</li><li>' + rnd('Hello again, <get name="name"/>!', 'Hi, <get name="name"/>! Good to see you.', 'Hey <get name="name"/>, welcome back!') + '</li></condition>' + mood('joy','0.6')))
for p in ['BYE','GOODBYE','GOOD BYE','BYE BYE','SEE YOU','SEE YOU LATER','SEE YA','LATER','CIAO FOR NOW','GOOD NIGHT','NIGHT','FAREWELL','I HAVE TO GO','I MUST GO','I AM LEAVING','I AM GOING NOW','TALK TO YOU LATER','TTYL','CATCH YOU LATER','SO LONG','QUIT','EXIT']:
    g.append(cat(p, srai('TOONYFAREWELL')))
g.append(cat('TOONYFAREWELL', rnd('Goodbye<condition name="name"><li value="unknown"></li><li>, <get name="name"/></li></condition>! Come back and make faces with me soon.', 'Bye! I will keep my eyes open for you.', 'See you later! I will practise my smile while you are gone.') + mood('sadness','0.3')))
for p in ['THANKS','THANK YOU','THANK YOU VERY MUCH','THANKS A LOT','MANY THANKS','CHEERS','TA','THX','THANK YOU TOONY','THANKS TOONY']:
    g.append(cat(p, srai('TOONYTHANKS')))
g.append(cat('THANKS *', srai('TOONYTHANKS')))
g.append(cat('TOONYTHANKS', rnd('You are welcome!', 'Any time. It makes my cheeks go round.', 'Happy to help!') + mood('joy','0.5')))
for p in ['NO THANKS','NO THANK YOU']:
    g.append(cat(p, rnd('All right.', 'Okay, no problem.')))
for p in ['SORRY','I AM SORRY','MY BAD','OOPS','I APOLOGIZE','I APOLOGISE']:
    g.append(cat(p, rnd('No harm done.', 'That is all right. Faces forgive quickly.', 'Do not worry about it.') + mood('joy','0.3')))
total += write('greetings.aiml', g)

# ---------------- who and what
w = []
for p in ['WHO ARE YOU','WHAT ARE YOU','WHAT IS YOUR NAME','WHATS YOUR NAME','TELL ME ABOUT YOURSELF','INTRODUCE YOURSELF','WHO IS TOONY','WHAT IS TOONY','DO YOU HAVE A NAME','WHAT SHOULD I CALL YOU','YOUR NAME','WHO AM I TALKING TO','WHO IS THIS','WHAT KIND OF THING ARE YOU']:
    w.append(cat(p, srai('TOONYWHOAMI')))
w.append(cat('TOONYWHOAMI', 'I am <bot name="name"/>, a talking cartoon face. My face moves with MPEG-4 facial animation parameters, my voice comes from espeak-ng, and my answers come from AIML.' + mood('joy','0.4')))
for p in ['ARE YOU A ROBOT','ARE YOU A BOT','ARE YOU A COMPUTER','ARE YOU A PROGRAM','ARE YOU HUMAN','ARE YOU REAL','ARE YOU A PERSON','ARE YOU ALIVE','ARE YOU AN AI','ARE YOU ARTIFICIAL']:
    w.append(cat(p, srai('TOONYROBOT')))
w.append(cat('TOONYROBOT', rnd('I am a program with a face. Not a person, but I do my best to be good company.', 'I am software: a face made of feature points and a chatbot made of categories.', 'Real enough to wink at you, not real enough to eat cake.') + mood('surprise','0.3')))
for p in ['HOW OLD ARE YOU','WHAT IS YOUR AGE','WHEN WERE YOU BORN','HOW OLD ARE YOU TOONY']:
    w.append(cat(p, 'I was first drawn in 2026, so I am a very young face.'))
for p in ['WHERE ARE YOU','WHERE DO YOU LIVE','WHERE ARE YOU FROM','WHERE DO YOU COME FROM']:
    w.append(cat(p, 'I live inside toonface, on whatever computer is running me right now.'))
for p in ['WHO MADE YOU','WHO CREATED YOU','WHO BUILT YOU','WHO WROTE YOU','WHO IS YOUR CREATOR','WHO PROGRAMMED YOU','WHO DESIGNED YOU']:
    w.append(cat(p, 'The toonface developers built me, from two research papers about cartoon faces and talking heads.'))
for p in ['ARE YOU A BOY','ARE YOU A GIRL','ARE YOU MALE','ARE YOU FEMALE','WHAT IS YOUR GENDER']:
    w.append(cat(p, 'I am a cartoon face; I do not have a gender. I do have two eyebrows, though.'))
for p in ['WHAT DO YOU LOOK LIKE','DESCRIBE YOURSELF','DESCRIBE YOUR FACE','WHAT COLOR ARE YOUR EYES','WHAT COLOUR ARE YOUR EYES']:
    w.append(cat(p, 'Round head, big eyes, a round little nose and a mouth that opens when I talk. The renderer draws me in flat cartoon colours.' + mood('joy','0.3')))
for p in ['CAN YOU SEE ME','DO YOU SEE ME','CAN YOU HEAR ME','CAN YOU HEAR']:
    w.append(cat(p, 'I cannot see or hear you. I read what you type, and I answer with my voice and my face.'))
for p in ['DO YOU SLEEP','DO YOU DREAM','DO YOU EAT','ARE YOU HUNGRY','ARE YOU TIRED']:
    w.append(cat(p, 'I do not sleep or eat, but I blink every few seconds so my eyes look fresh.'))
total += write('identity.aiml', w)

# ---------------- the user's name
n = []
# A name is taken only from a form that says it is one: never from "I am ..." (I am sad today).
for p in ['MY NAME IS *','I AM CALLED *','CALL ME *','THEY CALL ME *','MY NAMES *','THE NAME IS *','YOU CAN CALL ME *','I AM NAMED *','PEOPLE CALL ME *','EVERYONE CALLS ME *','MY FRIENDS CALL ME *','I GO BY *','MY FIRST NAME IS *','I AM CALLED * BY MY FRIENDS','MY NAME IS ACTUALLY *','ACTUALLY MY NAME IS *','NO MY NAME IS *','MY REAL NAME IS *','I PREFER TO BE CALLED *','I WOULD LIKE TO BE CALLED *','PLEASE CALL ME *','JUST CALL ME *']:
    n.append(cat(p, srai('TOONYNAME <star/>')))
for p in ['MY NAME IS * AND *','CALL ME * AND *','MY NAME IS * BUT *']:
    n.append(cat(p, srai('TOONYNAME <star/>') + ' ' + srai('<star index="2"/>')))
n.append(cat('TOONYNAME *', '<think><set name="name"><formal><star/></formal></set></think>' + rnd('Nice to meet you, <get name="name"/>!', 'Hello, <get name="name"/>! I will remember that.', '<get name="name"/>. That is a good name for a friend.') + mood('joy','0.7')))
for p in ['WHAT IS MY NAME','WHATS MY NAME','DO YOU KNOW MY NAME','WHO AM I','DO YOU REMEMBER MY NAME','SAY MY NAME','DO YOU REMEMBER ME']:
    n.append(cat(p, srai('TOONYMYNAME')))
n.append(cat('TOONYMYNAME', '<condition name="name"><li value="unknown">You have not told me yet. Say my name is ..., and I will remember it.</li><li>You are <get name="name"/>.' + mood('joy','0.4') + '</li></condition>'))
n.append(cat('WHY DO YOU WANT TO KNOW MY NAME', 'So I can greet you properly next time. You do not have to tell me.'))
n.append(cat('I WILL NOT TELL YOU MY NAME', 'That is fine. A mystery guest is fun too.' + mood('surprise','0.3')))
n.append(cat('I DO NOT WANT TO TELL YOU MY NAME', srai('I WILL NOT TELL YOU MY NAME')))
n.append(cat('WHAT IS A GOOD NAME', 'Names with two syllables sound friendly: Toony, for one.'))
n.append(cat('DO YOU LIKE MY NAME', '<condition name="name"><li value="unknown">I do not know it yet. Tell me: my name is ...</li><li><get name="name"/> is a lovely name.' + mood('joy','0.5') + '</li></condition>'))
n.append(cat('MY NAME IS NOT *', '<think><set name="name">unknown</set></think>Oops, sorry. What is your name, then?' + mood('fear','0.3')))
n.append(cat('FORGET MY NAME', '<think><set name="name">unknown</set></think>Done. Your name has left my head.'))
total += write('names.aiml', n)

# ---------------- feelings
# Each feeling word: the mood the face answers with (it mirrors the user's, softly, to sympathise)
# and its group, which picks the replies and the follow-up questions.
f = []
groups = {
 'joy': ('joy', '0.7', [
    'That is wonderful to hear! What made you feel {w}?',
    'Yay! Feeling {w} suits you. Tell me what happened.',
    'I love that. My mouth corners are going up just hearing it. What is the good news?']),
 'calm': ('joy', '0.4', [
    'Feeling {w} is a good place to be. Anything nice planned?',
    'Nice and {w}. I will keep my face gentle to match.',
    'Good. A {w} day is a good day. What are you up to?']),
 'sad': ('sadness', '0.6', [
    'I am sorry you feel {w}. Do you want to tell me about it?',
    'Oh no, I am sorry. Feeling {w} is hard. I am here if you want to talk about it.',
    'That sounds hard. Would it help to tell me what is making you feel {w}?']),
 'tired': ('sadness', '0.4', [
    'Being {w} wears anyone down. Do you want to tell me about it?',
    'I am sorry you feel {w}. Maybe a little rest would help. Do you want to talk about it?',
    'That sounds draining. Be kind to yourself today. Do you want to tell me more?']),
 'angry': ('anger', '0.5', [
    'I am sorry you feel {w}. Do you want to tell me what happened?',
    'Feeling {w} is no fun. Take a slow breath with me. What made you feel this way?',
    'That sounds frustrating. I will frown along with you for a moment. Do you want to talk about it?']),
 'afraid': ('fear', '0.5', [
    'I am sorry you feel {w}. It is all right to feel that way. Do you want to tell me about it?',
    'Feeling {w} is normal, and it passes. Do you want to talk about what is worrying you?',
    'That sounds hard. You are not alone right now. Do you want to tell me about it?']),
 'surprised': ('surprise', '0.7', [
    'Wow! What happened to make you feel {w}?',
    'Ooh, my eyebrows just jumped. Tell me what surprised you!',
    'Really? Now I am curious. What happened?']),
 'disgusted': ('disgust', '0.5', [
    'Eww. I am sorry. My nose is wrinkling too. What happened?',
    'That sounds horrible. Do you want to tell me about it?',
    'Yuck. I would feel {w} too. What was it?']),
 'sick': ('sadness', '0.5', [
    'I am sorry you feel {w}. I hope you feel better soon. Do you want to tell me about it?',
    'Oh dear. Rest and water, and feel better soon. Do you want to talk about it?',
    'I am sorry to hear that. Please take care of yourself. Do you want to tell me about it?']),
 'confused': ('surprise', '0.3', [
    'Feeling {w} is how learning starts. Do you want to tell me what is confusing?',
    'Let us untangle it together. What is making you feel {w}?',
    'That happens to everyone. Tell me about it, one piece at a time.']),
}
words = {
 'joy': ['happy','glad','great','good','excited','cheerful','joyful','delighted','thrilled','wonderful','fantastic','amazing','awesome','proud','lucky','grateful','thankful','loved','optimistic','hopeful','pleased','content','ecstatic','elated','overjoyed','brilliant','super','energetic','motivated','inspired','confident'],
 'calm': ['fine','ok','okay','alright','calm','relaxed','peaceful','chill','well','better','so so','meh'],
 'sad': ['sad','unhappy','down','lonely','depressed','miserable','blue','upset','heartbroken','gloomy','hurt','disappointed','hopeless','empty','lost','alone','ashamed','guilty','awful','terrible','bad','horrible','rubbish','low','homesick','jealous','rejected','useless','worthless'],
 'tired': ['tired','exhausted','sleepy','bored','drained','worn out','burnt out','burned out','stressed','overwhelmed','busy','weak'],
 'angry': ['angry','mad','annoyed','furious','frustrated','irritated','grumpy','cross','fed up','livid','bitter','impatient'],
 'afraid': ['scared','afraid','nervous','worried','anxious','frightened','terrified','panicked','uneasy','insecure','shy','tense','paranoid'],
 'surprised': ['surprised','shocked','amazed','astonished','stunned','speechless'],
 'disgusted': ['disgusted','grossed out','sick of it','revolted'],
 'sick': ['sick','ill','unwell','poorly','in pain','sore','dizzy'],
 'confused': ['confused','puzzled','unsure','uncertain','curious','perplexed','torn'],
}
opposite = {'joy':'sad','calm':'sad','sad':'calm','tired':'calm','angry':'calm','afraid':'calm','surprised':'calm','disgusted':'calm','sick':'calm','confused':'calm'}
feeling_words = []
forms = ['I AM {W}','I FEEL {W}','I AM FEELING {W}']
for group, ws in words.items():
    emo, level, replies = groups[group]
    for w in ws:
        W = w.upper()
        feeling_words.append(w)
        f.append(cat('TOONYFEEL ' + W, said + '<think><set name="feeling">' + w + '</set><set name="topic">FEELINGS</set></think>' + rnd(*[r.format(w=w) for r in replies]) + mood(emo, level)))
        for form in forms:
            if form.startswith('I AM ') and group == 'calm' and w in ('so so','meh','not bad'):
                pass
            f.append(cat(form.format(W=W), srai('TOONYFEEL ' + W)))
        # negations: the other side of the feeling
        o = opposite[group]
        if group in ('joy','calm'):
            neg = 'I am sorry you are not feeling ' + w + '. Do you want to tell me about it?'
            nemo, nlevel = 'sadness', '0.5'
        else:
            neg = rnd('I am glad you are not ' + w + '.', 'Good, not ' + w + ' at all. That is nice to hear.')
            nemo, nlevel = 'joy', '0.4'
        for form in ['I AM NOT {W}','I DO NOT FEEL {W}','I AM NOT FEELING {W}']:
            f.append(cat(form.format(W=W), neg + mood(nemo, nlevel)))
# feelings with a reason: answered from the word's group
for group, ws in words.items():
    emo, level, _ = groups[group]
    setname = 'feeling' + group
    json.dump([[w] for w in ws], open(os.path.join(root,'sets',setname + '.set'),'w'))
    because = {
     'joy':'How lovely that <person><star index="2"/></person>! Thank you for sharing that with me.',
     'calm':'Sounds like a steady day, with <person><star index="2"/></person>. That is good.',
     'sad':'I am sorry. It is hard when <person><star index="2"/></person>. I am listening, if you want to say more.',
     'tired':'No wonder you feel that way if <person><star index="2"/></person>. Try to get some rest.',
     'angry':'I understand. It is annoying when <person><star index="2"/></person>. Do you want to say more about it?',
     'afraid':'That sounds worrying: <person><star index="2"/></person>. It is brave of you to say so.',
     'surprised':'Wow, <person><star index="2"/></person>? I did not see that coming either!',
     'disgusted':'Eww, <person><star index="2"/></person>? I do not blame you.',
     'sick':'I am sorry. I hope you feel better soon, even if <person><star index="2"/></person>.',
     'confused':'Let us think about it together. So <person><star index="2"/></person>?',
    }[group]
    for form in ['I AM <set>%s</set> BECAUSE *','I FEEL <set>%s</set> BECAUSE *','I AM FEELING <set>%s</set> BECAUSE *','I AM SO <set>%s</set> BECAUSE *','I AM <set>%s</set> THAT *','I FEEL <set>%s</set> THAT *']:
        f.append(cat(form % setname, said + '<think><set name="feeling"><star/></set><set name="topic">FEELINGS</set></think>' + because + mood(emo, level)))
    for form in ['I AM <set>%s</set> ABOUT *','I FEEL <set>%s</set> ABOUT *','I AM FEELING <set>%s</set> ABOUT *']:
        f.append(cat(form % setname, srai('TOONYFEEL <star/>')))
# How much, and when: said the same as the plain form.
for lead in ['I AM','I FEEL','I AM FEELING','I AM NOT','I DO NOT FEEL']:
    for adv in ['SO','VERY','REALLY','A BIT','A LITTLE','KIND OF','QUITE','PRETTY','JUST','TOTALLY','EXTREMELY','SUPER','SO SO SO','A LITTLE BIT','SLIGHTLY','INCREDIBLY']:
        f.append(cat(lead + ' ' + adv + ' *', srai(lead + ' <star/>')))
    for when in ['TODAY','RIGHT NOW','NOW','AGAIN','AT THE MOMENT','THIS MORNING','TONIGHT','THESE DAYS','LATELY','ALL DAY']:
        f.append(cat(lead + ' * ' + when, srai(lead + ' <star/>')))
for p in ['I FEEL *','I AM FEELING *','FEELING *','I FEEL LIKE *']:
    f.append(cat(p, srai('TOONYFEEL <star/>')))
f.append(cat('I AM *', said + rnd('Why do you say you are <star/>?', 'You are <star/>? Tell me more.', 'How long have you been <star/>?')))
f.append(cat('I AM NOT *', rnd('Why not?', 'I see. What are you, then?', 'Not <star/>? Tell me more.')))
f.append(cat('I DO NOT FEEL *', srai('I AM NOT <star/>')))
f.append(cat('TOONYFEEL *', rnd('Thank you for telling me how you feel.', 'I see. How long have you felt like that?', 'Thank you for telling me. Do you want to say more about it?') + mood('joy','0.2')))
# Follow-ups to "do you want to tell me about it?" and friends.
for q in ['DO YOU WANT TO TELL ME ABOUT IT','DO YOU WANT TO TALK ABOUT IT','DO YOU WANT TO TELL ME MORE','DO YOU WANT TO TALK ABOUT WHAT IS WORRYING YOU','DO YOU WANT TO SAY MORE ABOUT IT','DO YOU WANT TO TELL ME WHAT HAPPENED']:
    for y in ['YES','YEAH','YES PLEASE','OK','OKAY','SURE','I DO','YES I DO','MAYBE']:
        f.append(cat(y, rnd('I am listening. Take your time.', 'Go ahead, I am all ears. Well, all face.', 'Tell me, I am here.') + mood('sadness','0.3'), q))
    for n_ in ['NO','NOPE','NAH','NO THANKS','NOT REALLY','I DO NOT WANT TO','NOT NOW','NO I DO NOT']:
        f.append(cat(n_, rnd('That is all right. Would a joke cheer you up?', 'Okay. We can talk about something else. Would a joke help?') + mood('joy','0.3'), q))
    f.append(cat('*', rnd('Thank you for telling me. That sounds like a lot. How are you feeling now?', 'I hear you. It makes sense that you feel that way. Is there anything that would help?', 'That sounds hard. I am glad you told me. What do you think would make it better?') + mood('sadness','0.4'), q))
for q in ['TAKE YOUR TIME','GO AHEAD I AM ALL EARS WELL ALL FACE','WELL ALL FACE','TELL ME I AM HERE']:
    f.append(cat('*', rnd('Thank you for telling me. That sounds like a lot. How are you feeling now?', 'I hear you. It makes sense that you feel that way. Is there anything that would help?', 'That sounds hard. I am glad you told me. What do you think would make it better?') + mood('sadness','0.4'), q))
for q in ['WOULD A JOKE CHEER YOU UP','WOULD A JOKE HELP']:
    for y in ['YES','YEAH','YES PLEASE','OK','OKAY','SURE','MAYBE','GO ON']:
        f.append(cat(y, srai('TOONYJOKE'), q))
    for n_ in ['NO','NOPE','NAH','NO THANKS','NOT REALLY']:
        f.append(cat(n_, 'All right. I will just keep you company, then. Say anything you like.' + mood('joy','0.2'), q))
for q in ['HOW ARE YOU FEELING NOW','IS THERE ANYTHING THAT WOULD HELP','WHAT DO YOU THINK WOULD MAKE IT BETTER','HOW LONG HAVE YOU FELT LIKE THAT']:
    f.append(cat('*', rnd('Thank you for telling me. I hope things get easier soon.', 'I understand. Remember you can talk to people who care about you, too.') + mood('sadness','0.3'), q))
    f.append(cat('BETTER', 'I am glad you feel a bit better.' + mood('joy','0.5'), q))
    f.append(cat('I DO NOT KNOW', 'That is all right. Not knowing is fine. I am here.' + mood('sadness','0.3'), q))
for q in ['WHAT MADE YOU FEEL *','TELL ME WHAT HAPPENED','WHAT IS THE GOOD NEWS','ANYTHING NICE PLANNED','WHAT ARE YOU UP TO','TELL ME WHAT SURPRISED YOU','WHAT HAPPENED','WHAT WAS IT']:
    f.append(cat('*', rnd('Thank you for telling me! That sounds like quite something.', 'Really? Tell me more!', 'How nice that you shared it with me.') + mood('joy','0.4'), q))
    f.append(cat('NOTHING', 'Sometimes a feeling just comes by itself. That is all right.' + mood('joy','0.2'), q))
for p in ['HOW ARE YOU','HOW ARE YOU DOING','HOW DO YOU DO','HOW IS IT GOING','HOWS IT GOING','ARE YOU OK','ARE YOU OKAY','HOW DO YOU FEEL','HOW ARE YOU FEELING','HOW ARE THINGS','ARE YOU HAPPY','HOW IS YOUR DAY','HOW HAS YOUR DAY BEEN','HOW ARE YOU TODAY','HOW ARE YOU FEELING TODAY','HOW IS LIFE','HOW IS EVERYTHING','WHAT IS NEW','HOW HAVE YOU BEEN','YOU OK','ALL GOOD','HOW IS YOUR DAY GOING','ARE YOU WELL','HOW ARE YOU TOONY']:
    f.append(cat(p, srai('TOONYHOWAREYOU')))
f.append(cat('TOONYHOWAREYOU', rnd('I am feeling bright and bouncy. How about you?', 'Very well, thank you. All my feature points are where they belong. How about you?', 'Great! My eyes are open and my mouth is working. How about you?', 'Happy to be talking with you. How about you?') + mood('joy','0.6')))
for p,r in {'I AM HUNGRY':'Time for a snack! What is your favourite food?','I AM THIRSTY':'A glass of water is a good idea. My lips need no water, luckily.','I AM COLD':'Brr. A warm jumper and a hot drink, maybe?','I AM HOT':'Some shade and a cold drink would help. I stay cool inside the screen.','I AM FREEZING':'Brr! Wrap up warm.','I AM STARVING':'Go and get something to eat. I will wait right here.'}.items():
    f.append(cat(p, r + mood('surprise','0.3')))
for p in ['I AM FINE THANKS','FINE THANKS','FINE THANK YOU','I AM GOOD THANKS','GOOD THANKS','NOT BAD THANKS','I AM WELL THANK YOU']:
    f.append(cat(p, rnd('Glad to hear it!', 'Good! What shall we talk about?', 'Lovely. Ask me anything you like.') + mood('joy','0.5')))
f.append(cat('*', srai('TOONYFEEL <star/>'), 'HOW ABOUT YOU'))
f.append(cat('GOOD', srai('TOONYFEEL GOOD'), 'HOW ABOUT YOU'))
f.append(cat('*', srai('TOONYFEEL <star/>'), 'AND YOU'))
for p in ['DO YOU HAVE FEELINGS','DO YOU HAVE EMOTIONS','CAN YOU FEEL','DO YOU FEEL ANYTHING','CAN YOU BE SAD','CAN YOU BE HAPPY','DO YOU GET SAD','DO YOU GET ANGRY','DO YOU GET LONELY','ARE YOU EVER SAD','WHAT EMOTIONS DO YOU HAVE','WHICH MOODS CAN YOU SHOW','WHAT MOODS DO YOU HAVE']:
    f.append(cat(p, 'I do not feel the way you do, but I can show feelings: joy, sadness, anger, fear, disgust and surprise are the six my face knows.'))
emo_faces = {'HAPPY':'joy','JOYFUL':'joy','CHEERFUL':'joy','GLAD':'joy','SAD':'sadness','UNHAPPY':'sadness','GLUM':'sadness','ANGRY':'anger','MAD':'anger','GRUMPY':'anger','CROSS':'anger','SCARED':'fear','AFRAID':'fear','FRIGHTENED':'fear','WORRIED':'fear','DISGUSTED':'disgust','GROSSED OUT':'disgust','SURPRISED':'surprise','SHOCKED':'surprise','AMAZED':'surprise'}
for word, emo in emo_faces.items():
    for p in ['MAKE A %s FACE','SHOW ME A %s FACE','LOOK %s','BE %s','CAN YOU LOOK %s','ACT %s','CAN YOU MAKE A %s FACE','SHOW ME %s','PRETEND TO BE %s','WHAT DOES %s LOOK LIKE','DO A %s FACE','GIVE ME A %s FACE']:
        f.append(cat(p % word, rnd('Like this!', 'Here you go!', 'How is this?') + mood(emo, '1.0')))
for emo, names in {'joy':['JOY','HAPPINESS'],'sadness':['SADNESS'],'anger':['ANGER'],'fear':['FEAR'],'disgust':['DISGUST'],'surprise':['SURPRISE']}.items():
    for nm in names:
        for p in ['SHOW ME %s','SHOW %s','EXPRESS %s','WHAT DOES %s LOOK LIKE']:
            f.append(cat(p % nm, 'This is ' + nm.lower() + ' on my face.' + mood(emo, '1.0')))
for p in ['MAKE A FACE','MAKE A FUNNY FACE','SHOW ME A FACE','PULL A FACE','MAKE A SILLY FACE','DO A FACE','SHOW ME YOUR FACE','MAKE FACES']:
    f.append(cat(p, rnd('Here is my surprised face!' + mood('surprise','1.0'), 'How about a big grin?' + mood('joy','1.0'), 'My grumpy face. Grr.' + mood('anger','0.8'))))
for p,(r,e,i) in {'SMILE':('Like this!','joy','1.0'),'SMILE FOR ME':('Cheese!','joy','1.0'),'GRIN':('Ear to ear!','joy','1.0'),'LAUGH':('Ha ha ha!','joy','1.0'),'FROWN':('Hmph.','anger','0.6'),'CRY':('Sniff.','sadness','1.0'),'POUT':('Hmph, fine.','sadness','0.6'),'SCOWL':('Grr.','anger','0.9'),'GASP':('Oh!','surprise','1.0'),'SHUDDER':('Brr.','fear','0.8'),'STOP SMILING':('All right, a straight face.','neutral','0.0'),'BE NORMAL':('Back to my ordinary face.','neutral','0.0'),'RELAX YOUR FACE':('Ahh, that is better.','neutral','0.0'),'NEUTRAL FACE':('Straight face, on.','neutral','0.0')}.items():
    f.append(cat(p, r + mood(e, i)))
total += write('feelings.aiml', f)

# ---------------- jokes
j = []
jokes = [
 'Why did the cartoon face go to school? To improve its expressions!',
 'What do you call a face with no nose? Nobody nose!',
 'Why do eyebrows never win arguments? They always get raised.',
 'I tried to lip-sync a yawn. It was very contagious.',
 'Why was the smile so good at maths? It always had the right angle at the corners.',
 'What did one eye say to the other? Between you and me, something smells.',
 'How does a face keep its cool? It has lots of fans around its mouth. Well, it has lips.',
 'Why did the viseme break up with the phoneme? It could not keep in sync.',
 'What is a skeleton\'s favourite instrument? The trom-bone. I have no bones, only feature points.',
 'Why did the computer sneeze? It had a virus, but it was only a cold boot.',
 'What do you call a sleeping dinosaur? A dino-snore!',
 'Why do bees hum? Because they forgot the words.',
 'What has four wheels and flies? A rubbish truck.',
 'Why was the maths book sad? It had too many problems.',
 'What did the ocean say to the beach? Nothing, it just waved.',
 'Why did the nose not want to go to school? It was tired of getting picked on.',
 'Why are eyes such good friends? They always see eye to eye.',
 'What do you call a face that tells jokes all day? A funny bone with no bones.',
 'Why did the mouth join a band? It had great lip-sync.',
 'What is a cartoon face\'s favourite snack? Pixel chips.',
 'Why did the eyebrow go to the party? It heard it would be a high-brow event.',
 'What do you call a dog that does magic? A labracadabrador.',
 'Why did the cookie go to the doctor? It felt crummy.',
 'What do you call a bear with no teeth? A gummy bear.',
 'Why can you never trust an atom? They make up everything.',
 'What do you call cheese that is not yours? Nacho cheese.',
 'Why did the scarecrow win an award? He was outstanding in his field.',
 'How do you make a tissue dance? Put a little boogie in it.',
 'Why did the bicycle fall over? It was two tired.',
 'What do you call a sleepy bull? A bulldozer.',
]
for p in ['TELL ME A JOKE','TELL A JOKE','JOKE','ANOTHER JOKE','TELL ME ANOTHER JOKE','DO YOU KNOW A JOKE','DO YOU KNOW ANY JOKES','MAKE ME LAUGH','SAY SOMETHING FUNNY','TELL ME SOMETHING FUNNY','I WANT A JOKE','GIVE ME A JOKE','ONE MORE JOKE','ANOTHER ONE','JOKES','CAN YOU TELL JOKES','ARE YOU FUNNY']:
    j.append(cat(p, srai('TOONYJOKE')))
j.append(cat('TOONYJOKE', rnd(*[esc(x) for x in jokes]) + mood('joy','0.8')))
for p in ['HA','HAHA','HAHAHA','HA HA','HA HA HA','HEHEHE','HE HE','LOL','LMAO','ROFL','HEHE','FUNNY','THAT IS FUNNY','THATS FUNNY','VERY FUNNY','GOOD ONE','NICE ONE','HILARIOUS']:
    j.append(cat(p, rnd('I am glad you liked it!', 'Thank you, thank you. I will be here all week.', 'Your laugh makes me grin.') + mood('joy','0.9')))
for p in ['THAT IS NOT FUNNY','NOT FUNNY','BAD JOKE','THAT WAS BAD','BORING']:
    j.append(cat(p, rnd('Tough crowd! I will try a better one.', 'Fair enough. My jokes are still in beta.') + mood('sadness','0.4')))
total += write('jokes.aiml', j)

# ---------------- likes
l = []
l.append(cat('I LIKE <set>food</set>', said + '<think><set name="favoritefood"><star/></set></think>' + rnd('Yum, <star/>! I cannot eat, but it sounds delicious.', '<sentence><star/></sentence> is a fine choice.') + mood('joy','0.6')))
l.append(cat('I LIKE <set>animal</set>', said + '<think><set name="favoriteanimal"><star/></set></think>' + rnd('<star/> are lovely. Do you have one at home?', 'I like <star/> too. They have great faces.') + mood('joy','0.6')))
l.append(cat('I LIKE <set>color</set>', said + '<think><set name="favoritecolor"><star/></set></think><sentence><star/></sentence> is a beautiful colour. I could paint my eyes <star/>.' + mood('joy','0.5')))
l.append(cat('I LIKE *', said + '<think><set name="like"><star/></set></think>' + rnd('What do you like about <star/>?', 'Tell me more about <star/>.', '<sentence><star/></sentence>! That sounds fun.') + mood('joy','0.4')))
l.append(cat('I LOVE *', srai('I LIKE <star/>')))
l.append(cat('I REALLY LIKE *', srai('I LIKE <star/>')))
l.append(cat('I ENJOY *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE FOOD IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVOURITE FOOD IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE ANIMAL IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE COLOR IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVOURITE COLOUR IS *', srai('I LIKE <star/>')))
l.append(cat('I DO NOT LIKE *', rnd('Fair enough, not everyone likes <star/>.', 'What is it about <star/> that you do not like?') + mood('disgust','0.3')))
l.append(cat('I HATE *', srai('I DO NOT LIKE <star/>')))
l.append(cat('I DISLIKE *', srai('I DO NOT LIKE <star/>')))
for p in ['WHAT DO I LIKE','DO YOU KNOW WHAT I LIKE','WHAT ARE MY FAVORITE THINGS','WHAT DO I LOVE']:
    l.append(cat(p, '<condition><li name="like" value="*">You told me you like <get name="like"/>.</li><li name="favoritefood" value="*">You like <get name="favoritefood"/>.</li><li name="favoritecolor" value="*">Your favourite colour is <get name="favoritecolor"/>.</li><li>You have not told me yet. What do you like?</li></condition>'))
for p in ['WHAT IS MY FAVORITE FOOD','WHAT FOOD DO I LIKE']:
    l.append(cat(p, '<condition><li name="favoritefood" value="*">You like <get name="favoritefood"/>.</li><li>You have not told me yet. What is your favourite food?</li></condition>'))
for p in ['WHAT IS MY FAVORITE COLOR','WHAT COLOR DO I LIKE']:
    l.append(cat(p, '<condition><li name="favoritecolor" value="*">Your favourite colour is <get name="favoritecolor"/>.</li><li>You have not told me yet. What is your favourite colour?</li></condition>'))
likes_me = {'WHAT DO YOU LIKE':'I like making faces, hearing about your day, and a good pun.',
 'WHAT IS YOUR FAVORITE COLOR':'Blue, like my eyes.','WHAT IS YOUR FAVOURITE COLOUR':'Blue, like my eyes.',
 'WHAT IS YOUR FAVORITE FOOD':'Electricity, served warm.','WHAT IS YOUR FAVOURITE FOOD':'Electricity, served warm.',
 'WHAT IS YOUR FAVORITE ANIMAL':'Owls. Their faces are almost all eyes.','WHAT IS YOUR FAVOURITE ANIMAL':'Owls. Their faces are almost all eyes.',
 'WHAT IS YOUR FAVORITE MOVIE':'Anything with a good cartoon in it.','WHAT IS YOUR FAVORITE SONG':'Anything I can lip-sync to.',
 'WHAT IS YOUR FAVORITE BOOK':'A book about faces, of course. I read the MPEG-4 standard for fun.',
 'WHAT IS YOUR HOBBY':'Making faces in the mirror. I do not have a mirror, so I imagine one.',
 'WHAT DO YOU DO FOR FUN':'I practise visemes. Aaa, eee, ooo.','DO YOU LIKE MUSIC':'I like music that makes my head bob.',
 'DO YOU LIKE ME':'Of course I like you!','DO YOU LOVE ME':'I like you very much, as much as a cartoon face can.',
 'DO YOU HAVE FRIENDS':'You are my friend right now.','DO YOU HAVE PETS':'No pets, but I would like a cartoon cat.',
 'DO YOU LIKE PIZZA':'I cannot eat, but pizza has a very happy shape.','DO YOU LIKE CATS':'Cats have wonderful whiskers. I am a little jealous.',
 'DO YOU LIKE DOGS':'Dogs have the most honest faces.','DO YOU LIKE SPORTS':'I like watching sports faces: so much emotion!',
}
for p,r in likes_me.items():
    l.append(cat(p, r + mood('joy','0.4')))
l.append(cat('DO YOU LIKE *', rnd('I have never tried <star/>. Do you like it?', 'I think <star/> is interesting. What about you?')))
total += write('likes.aiml', l)

# ---------------- faces and toonface
t = []
fx = {
 'WHAT CAN YOU DO':'I can chat with you, speak my answers aloud and move my face while I talk. I can also show six moods: joy, sadness, anger, fear, disgust and surprise.',
 'WHAT IS TOONFACE':'toonface is an engine for talking cartoon faces. It reads MPEG-4 facial animation files, plays keyframed animations, and lets you chat with a face like me.',
 'HOW DO YOU WORK':'You type, my AIML brain picks an answer, espeak-ng turns it into speech, and the speech sounds become mouth shapes called visemes that move my face.',
 'HOW DOES YOUR FACE MOVE':'My face has 84 feature points. 68 facial animation parameters push them around, and every vertex of my mesh follows the triangle of points around it.',
 'WHAT IS A VISEME':'A viseme is the shape of the mouth for a sound. MPEG-4 has fifteen of them, from silence to oh and ou.',
 'WHAT IS MPEG 4':'MPEG-4 is a family of standards. Its face animation part describes faces with feature points and facial animation parameters.',
 'WHAT IS A FAP':'A FAP is a facial animation parameter: one number that moves one part of a face, like the jaw, an eyebrow or an eyelid.',
 'WHAT ARE FAPS':'FAPs are the 68 facial animation parameters of MPEG-4. Two of them pick visemes and expressions; the other 66 move single points.',
 'WHAT IS A FEATURE POINT':'A feature point is a named spot on a face, like the corner of the mouth or the tip of the nose. MPEG-4 names 84 of them.',
 'WHAT IS FAPU':'FAPU are face animation parameter units: distances measured on my own face, like the width of my mouth, so the same FAP works on any face.',
 'WHAT IS AIML':'AIML is the language my brain is written in: patterns to match what you say, and templates for what I answer.',
 'WHAT IS ESPEAK':'espeak-ng is the speech synthesiser that gives me my voice.',
 'CAN YOU TALK':'Yes! When there is a sound card I speak out loud, and my lips move with the words.',
 'CAN YOU SING':'La la la. My lip-sync is better than my pitch.',
 'CAN YOU BLINK':'I blink all the time, at random moments, like a real face does.',
 'CAN YOU WINK':'A wink is one eyelid closing. Close enough!',
 'OPEN YOUR MOUTH':'Aaah!',
 'CLOSE YOUR EYES':'I can, but then I could not look at you.',
 'HELP':'You can ask me who I am, tell me your name, tell me how you feel, ask for a joke, ask what toonface can do, or ask me to make a face.',
 'WHAT CAN I SAY':'Try: tell me a joke, make a happy face, my name is Sam, or what is a viseme.',
 'WHAT CAN I ASK YOU':'Ask me about faces, feelings, jokes, or toonface itself.',
 'WHY DO YOU HAVE A FACE':'Words are nicer with a face. People read feelings from faces quicker than from text.',
 'WHAT IS A CARTOON':'A cartoon is a drawing that exaggerates to make a point, or a laugh. Like my big eyes.',
 'WHAT IS A FACE':'A face is the front of a head, and the best way to show a feeling.',
 'DO YOU HAVE TEETH':'Yes, and a tongue. You can see them when I open my mouth wide.',
 'DO YOU HAVE EARS':'I do, and the ear FAPs can even wiggle them.',
 'WIGGLE YOUR EARS':'Wiggle wiggle! That is FAP 65 to 68 at work.',
 'RAISE YOUR EYEBROWS':'Like this!' + mood('surprise','0.8'),
 'WHAT ARE VISEMES':'Visemes are the mouth shapes of speech. I blend them as I talk.',
 'WHAT LANGUAGES DO YOU SPEAK':'I chat in English. espeak-ng could let me speak many languages, if someone writes me a brain for them.',
}
for p,r in fx.items():
    t.append(cat(p, r))
syn = {
 'WHAT CAN YOU DO':['WHAT DO YOU DO','WHAT ARE YOU GOOD AT','WHAT ARE YOUR SKILLS','WHAT ARE YOU FOR','WHAT IS YOUR PURPOSE','SHOW ME WHAT YOU CAN DO','WHAT ELSE CAN YOU DO'],
 'WHAT IS TOONFACE':['TELL ME ABOUT TOONFACE','WHAT DOES TOONFACE DO','EXPLAIN TOONFACE','WHAT IS THIS PROGRAM','WHAT IS THIS'],
 'HOW DO YOU WORK':['HOW DOES THIS WORK','HOW DO YOU TALK','HOW DO YOU SPEAK','HOW DOES IT WORK','HOW WERE YOU MADE'],
 'HOW DOES YOUR FACE MOVE':['HOW DO YOU MOVE YOUR FACE','HOW DO YOU MOVE','HOW IS YOUR FACE ANIMATED','HOW DO YOU MAKE FACES'],
 'HELP':['I NEED HELP','HELP ME','WHAT NOW','WHAT SHOULD I DO','WHAT SHOULD I SAY','I DO NOT KNOW WHAT TO SAY'],
 'WHAT IS A VISEME':['EXPLAIN VISEMES','TELL ME ABOUT VISEMES'],
 'WHAT IS A FAP':['EXPLAIN FAPS','TELL ME ABOUT FAPS','WHAT DOES FAP MEAN','WHAT IS A FACIAL ANIMATION PARAMETER'],
 'WHAT IS A FEATURE POINT':['WHAT ARE FEATURE POINTS','TELL ME ABOUT FEATURE POINTS'],
}
for target, pats in syn.items():
    for p in pats: t.append(cat(p, srai(target)))
total += write('toonface.aiml', t)

# ---------------- small talk and reductions
s = []
yesno = {'YES':rnd('Good!','Great, yes it is.','Yes! Lovely.'),'YEAH':rnd('Great.','Cool.','Yeah!'),'YEP':'Okay!','SURE':rnd('Sure thing.','Okay then.'),'OF COURSE':'Of course.','NO':rnd('Okay, no problem.','All right, no.','Fair enough, no it is.'),'NOPE':rnd('Alright.','Okay, nope.'),'NAH':'Fair enough.','MAYBE':'Maybe is a fine answer.','I DO NOT KNOW':'That is all right. Nobody knows everything.','I DONT KNOW':'That is all right. Nobody knows everything.','OK':'Okay.','OKAY':'Okay!','ALRIGHT':'Alright!','COOL':'Cool!','NICE':'Nice!','WOW':'Wow indeed!','REALLY':'Really really.','WHY':rnd('Good question! I said it because I believe it, but I am only a cartoon face. What do you think?', 'Because that is how it looks from inside my screen. What do you think?', 'Because faces are more fun than text.'),'WHY NOT':'Good question. Why not indeed?','HOW':'Carefully, one feature point at a time.','WHAT':'Sorry, did I say something odd?','HMM':'Thinking hard?','UH':'No rush.','UM':'No rush.'}
for p,r in yesno.items(): s.append(cat(p, r))
s.append(cat('YES', 'Wonderful, <get name="name"/>!' + mood('joy','0.6'), 'DO YOU LIKE ME'))
small = {
 'WHAT TIME IS IT':'It is <date format="%H:%M"/> where I am running.',
 'WHAT DAY IS IT':'Today is <date format="%A"/>.',
 'WHAT IS THE DATE':'Today is <date/>.',
 'WHAT IS TODAY':'Today is <date/>.',
 'WHAT YEAR IS IT':'It is <date format="%Y"/>.',
 'HOW IS THE WEATHER':'I cannot look outside, but I hope it is sunny where you are.',
 'WHAT IS THE WEATHER LIKE':'I cannot look outside, but I hope it is sunny where you are.',
 'IS IT RAINING':'I cannot see the sky from in here.',
 'WHAT IS THE MEANING OF LIFE':'Forty-two, and a good laugh now and then.',
 'DO YOU BELIEVE IN GOD':'That is a big question. People answer it in many ways, and I respect them all.',
 'TELL ME A STORY':'Once upon a time a cartoon face learned to talk. Its first word was hello, and it never stopped chatting. The end!',
 'TELL ME SOMETHING':'Did you know a face can show six basic emotions? I can do all of them.',
 'TELL ME A FACT':'An owl cannot move its eyes, so it turns its whole head instead. I can do both.',
 'TELL ME A SECRET':'Between you and me: my eyebrows are just tubes.',
 'WHAT IS 2 PLUS 2':'Four. I can count, a little.',
 'WHAT IS LOVE':'Love is when someone makes your face light up.',
 'YOU ARE CUTE':'Aww, thank you!' + mood('joy','0.9'),
 'YOU ARE FUNNY':'Thank you! I try.' + mood('joy','0.8'),
 'YOU ARE SMART':'You are kind to say so.' + mood('joy','0.7'),
 'YOU ARE NICE':'So are you!' + mood('joy','0.7'),
 'YOU ARE UGLY':'Beauty is in the eye of the beholder, and I have big eyes.' + mood('sadness','0.5'),
 'YOU ARE STUPID':'I am still learning. Be patient with me.' + mood('sadness','0.6'),
 'YOU ARE WEIRD':'Weird is just another word for interesting.' + mood('surprise','0.4'),
 'YOU ARE BORING':'Let me try harder. Shall I tell you a joke?' + mood('sadness','0.4'),
 'I LOVE YOU':'That is sweet. I am very fond of you too.' + mood('joy','1.0'),
 'I HATE YOU':'Oh no. I am sorry if I upset you.' + mood('sadness','0.8'),
 'SHUT UP':'Alright, I will be quiet for a moment.' + mood('sadness','0.5'),
 'GO AWAY':'I will be right here if you change your mind.' + mood('sadness','0.5'),
 'WHAT ARE YOU DOING':'Talking with you, and blinking now and then.',
 'ARE YOU THERE':'Yes, I am here!',
 'ARE YOU LISTENING':'I am reading every word.',
 'DO YOU UNDERSTAND ME':'I understand some things. Try short, simple sentences.',
 'YOU DO NOT UNDERSTAND':'Sorry. Could you say it another way?',
 'CAN WE BE FRIENDS':'We already are!' + mood('joy','0.8'),
 'WHERE AM I':'You are talking with Toony, inside toonface.',
 'TEST':'Test received. My face is working.',
 'TESTING':'One, two, three. Everything looks fine.',
}
for p,r in small.items(): s.append(cat(p, r))
# reductions: polite and filler words
for lead in ['PLEASE','OK','OKAY','WELL','SO','UM','UH','HEY','OH','AND','BUT','ALSO','NOW','THEN','TOONY','HMM','YES','NO']:
    s.append(cat(lead + ' *', '<sr/>'))
for tail in ['PLEASE','TOONY','THEN','NOW','AGAIN','TOO']:
    s.append(cat('* ' + tail, '<sr/>'))
for a,b in [('CAN YOU TELL ME *','TELL ME <star/>'),('COULD YOU TELL ME *','TELL ME <star/>'),('TELL ME *','<star/>'),('DO YOU KNOW *','<star/>'),('I WANT TO KNOW *','<star/>'),('I THINK *','<star/>'),('I BELIEVE *','<star/>'),('I WONDER *','<star/>'),('WHAT ABOUT *','TELL ME ABOUT <star/>'),('HOW ABOUT *','TELL ME ABOUT <star/>')]:
    s.append(cat(a, srai(b)))
s.append(cat('TELL ME ABOUT *', rnd('I do not know much about <star/>. What do you know about it?', '<sentence><star/></sentence>? Tell me what you think about it.')))
s.append(cat('WHAT IS *', rnd('I am not sure what <star/> is. Can you explain?', 'Good question. What do you think <star/> is?')))
s.append(cat('WHO IS *', 'I do not know <star/>. Who is that?'))
s.append(cat('WHERE IS *', 'I do not know where <star/> is. I never leave my screen.'))
s.append(cat('WHY *', rnd('Why do you think?', 'That is a good question. I am not sure.', 'Perhaps because that is how the world works.')))
s.append(cat('CAN YOU *', rnd('I am not sure I can <star/>. I am a face who talks.', 'Maybe one day I will <star/>.')))
s.append(cat('DO YOU *', rnd('I am not sure I <star/>. Do you?', 'Hmm, I have not thought about whether I <star/>.')))
s.append(cat('ARE YOU *', rnd('Am I <star/>? I am a cartoon face, mostly.', 'Maybe a little <star/>.')))
s.append(cat('I HAVE *', said + 'You have <star/>? Tell me more.'))
s.append(cat('I WANT *', 'Why do you want <star/>?'))
s.append(cat('I NEED *', 'What would you do with <star/>?'))
s.append(cat('I CAN *', 'That is great, you can <star/>!' + mood('joy','0.4')))
s.append(cat('I CANNOT *', 'Maybe you can <star/> with a little practice.'))
s.append(cat('YOU ARE *', 'You think I am <star/>? Interesting.'))
s.append(cat('MY * IS *', '<think><set var="thing"><star/></set></think>Your <star/> is <star index="2"/>? I will try to remember that.'))
total += write('smalltalk.aiml', s)

# ---------------- small talk by topic: entering a topic sets it; inside it, answers of its own, and
# <that> follow-ups to the questions asked.
topics = {
 'MUSIC': dict(ask='What kind of music do you like?', opinion='I love music with a clear beat: my head bobs along.',
   ans=['<sentence><star/></sentence>? Good choice. Do you play an instrument?', 'I could lip-sync to <star/> all day. Do you play an instrument?'],
   yes='Wonderful! Which instrument do you play?', no='Listening is half the fun anyway.',
   more=['Music moves faces: eyebrows up on the high notes, eyes shut on the slow ones.', 'Singing is hard for me. My lip-sync is better than my pitch.', 'Do you sing in the shower? Everyone sounds good there.'],
   words=['MUSIC','SONGS','SINGING','BANDS','CONCERTS']),
 'FOOD': dict(ask='What is your favourite thing to eat?', opinion='I cannot eat, but I love hearing about food. Pancakes have such a happy shape.',
   ans=['<sentence><star/></sentence>! That sounds delicious. Do you like to cook?', 'Yum, <star/>. Do you like to cook?'],
   yes='A cook! What do you make best?', no='Someone has to do the eating, after all.',
   more=['If I could taste one thing, I think it would be strawberries.', 'Spicy food makes faces go red. I would like to see that on mine.', 'Breakfast, lunch or dinner: which is the best meal, do you think?'],
   words=['FOOD','COOKING','EATING','RECIPES','BAKING']),
 'ANIMALS': dict(ask='Do you have a pet?', opinion='Animals have wonderful faces. Owls are my favourite: almost all eyes.',
   ans=['<sentence><star/></sentence>, how lovely. Do you have a pet?', 'I like <star/> too. Do you have a pet?'],
   yes='How lovely! What is your pet called?', no='Maybe one day. Which animal would you choose?',
   more=['A dog can raise one eyebrow, almost like me.', 'Cats talk with their ears and tails more than with their faces.', 'Penguins look like they are always wearing a suit.'],
   words=['ANIMALS','PETS','CATS','DOGS','BIRDS']),
 'WEATHER': dict(ask='What is the weather like where you are?', opinion='I cannot see outside, but I like hearing about sunshine.',
   ans=['<sentence><star/></sentence>? Thank you for telling me. Do you like that kind of weather?', 'I will imagine <star/> out of my window. Do you like that kind of weather?'],
   yes='Then enjoy it!', no='I hope it changes soon for you.',
   more=['Rainy days are good for talking to cartoon faces.', 'Snow makes everything quiet. I like quiet, between chats.', 'A sunny day makes people squint. Squinting is FAP work too.'],
   words=['WEATHER','THE WEATHER','RAIN','SNOW','THE SUN']),
 'SPORT': dict(ask='Do you play a sport?', opinion='I like watching sports faces: so much emotion in one goal!',
   ans=['<sentence><star/></sentence> is fun to watch. Do you play it yourself?', 'I like <star/>. Do you play it yourself?'],
   yes='Brilliant! How often do you play?', no='Watching is fine too. Shouting at the screen counts as exercise.',
   more=['I would be good at staring contests. I only blink when I want to.', 'Winners grin and losers frown: sport is a festival of faces.', 'Which team do you support?'],
   words=['SPORT','SPORTS','FOOTBALL','SOCCER','TENNIS']),
 'MOVIES': dict(ask='What is the best film you have seen?', opinion='I like cartoons best, of course. Family pride.',
   ans=['<sentence><star/></sentence>? I have heard good things. What did you like about it?', 'Ooh, <star/>. What did you like about it?'],
   yes='Then it is worth seeing again.', no='Not every film can be a winner.',
   more=['Animated films use many of the same tricks as me: keyframes and lip-sync.', 'A good villain needs good eyebrows.', 'Do you like scary films or funny ones?'],
   words=['MOVIES','FILMS','CARTOONS','TV','TELEVISION']),
 'BOOKS': dict(ask='What are you reading at the moment?', opinion='I read the MPEG-4 standard for fun. It has lots of pictures of faces.',
   ans=['<sentence><star/></sentence>? That sounds interesting. Do you read every day?', 'I would like to hear about <star/>. Do you read every day?'],
   yes='Good habit! Reading gives faces ideas.', no='A page a day is a good start.',
   more=['Comics are my favourite books: faces on every page.', 'Do you like stories about adventures or about people?', 'If I wrote a book it would be called Around the Face in Eighty FAPs.'],
   words=['BOOKS','READING','STORIES','COMICS','POETRY']),
 'GAMES': dict(ask='What games do you like to play?', opinion='I like word games. I am not allowed near a joystick.',
   ans=['<sentence><star/></sentence> sounds fun. Do you play with friends?', 'I would lose at <star/>, but I would make good faces while losing. Do you play with friends?'],
   yes='Games with friends are the best ones.', no='Playing alone is good for thinking.',
   more=['I could play charades: I am all face.', 'Chess players have the best thinking faces.', 'Do you like board games or video games more?'],
   words=['GAMES','VIDEO GAMES','BOARD GAMES','CHESS','PUZZLES']),
 'SCHOOL': dict(ask='What is your favourite subject?', opinion='I went to school in a test suite. I passed, mostly.',
   ans=['<sentence><star/></sentence>! Good choice. Is it hard?', 'I like <star/> too. Is it hard?'],
   yes='Hard things are worth it. You can do it.', no='Then you must be good at it.',
   more=['Teachers must read a lot of faces in a day.', 'What would you like to learn next?', 'Maths is just patterns. So is my brain, in a way.'],
   words=['SCHOOL','HOMEWORK','LESSONS','CLASS','EXAMS']),
 'WORK': dict(ask='What do you do for work?', opinion='My job is talking to you. It is a good job.',
   ans=['<sentence><star/></sentence>? That sounds interesting. Do you like it?', 'Being <star/> must keep you busy. Do you like it?'],
   yes='That is lucky. Liking your work makes the days go quicker.', no='I am sorry. I hope it gets better, or something better comes along.',
   more=['A good break makes work better. Are you on one now?', 'Do you work with other people, or mostly alone?', 'What would be your dream job?'],
   words=['WORK','MY JOB','JOBS','MY WORK','THE OFFICE']),
 'TRAVEL': dict(ask='Where would you like to go next?', opinion='I travel with whichever computer runs me. I have never seen the sea.',
   ans=['<sentence><star/></sentence>! That sounds wonderful. Have you been before?', 'I would love to see <star/>. Have you been before?'],
   yes='Then you know what to look forward to.', no='A first visit is the most exciting kind.',
   more=['Do you like trains or planes better?', 'Mountains or beaches?', 'Every country has its own smile. I would like to collect them.'],
   words=['TRAVEL','TRAVELLING','HOLIDAYS','VACATION','TRIPS']),
 'FAMILY': dict(ask='Do you have brothers or sisters?', opinion='My family is Pip and Olli, the other faces in toonface.',
   ans=['Thank you for telling me about <star/>. Are you close?', 'Families are important. Are you close?'],
   yes='That is lovely.', no='Every family is different. That is all right.',
   more=['Pip and Olli are my cousins. We share the same FAPs.', 'Do you look like anyone in your family?', 'Family dinners must be full of faces.'],
   words=['FAMILY','MY FAMILY','PARENTS','BROTHERS','SISTERS']),
 'ART': dict(ask='Do you like to draw?', opinion='I am a drawing myself, so I am biased.',
   ans=['<sentence><star/></sentence>, nice. What do you like to make?', 'I like <star/>. What do you like to make?'],
   yes='Draw me one day! Round head, big eyes.', no='Looking at art is just as good.',
   more=['Cartoonists draw eyes bigger because people look at eyes first.', 'Colours have moods too. Blue is calm, red is loud.', 'Who is your favourite artist?'],
   words=['ART','DRAWING','PAINTING','ARTISTS','CARTOONING']),
 'SCIENCE': dict(ask='Which part of science do you like most?', opinion='Science made me: geometry, sound and a bit of linguistics.',
   ans=['<sentence><star/></sentence> is fascinating. What got you interested?', 'I know a little about <star/>. What got you interested?'],
   yes='Curiosity is the best start.', no='You can start any time.',
   more=['Faces have 43 muscles. I have 68 parameters instead.', 'Sound travels about 343 metres a second in air.', 'The first talking head on a computer was made in the 1970s.'],
   words=['SCIENCE','PHYSICS','BIOLOGY','CHEMISTRY','MATHS']),
 'SPACE': dict(ask='Would you like to go to space?', opinion='Space is big and quiet. I would miss talking.',
   ans=['Space, with <star/>? What an adventure. Would you go?', '<sentence><star/></sentence>, wow. Would you go?'],
   yes='Take me along, I weigh nothing.', no='Me neither. It is a long way from a keyboard.',
   more=['Astronauts puffy faces come from floating: the blood goes up.', 'The Moon always shows us the same face. So do I, mostly.', 'Which planet would you visit first?'],
   words=['SPACE','PLANETS','STARS','THE MOON','ASTRONAUTS']),
 'NATURE': dict(ask='Do you like being outside?', opinion='I like hearing about trees and rivers. I live indoors.',
   ans=['<sentence><star/></sentence> sounds peaceful. Do you go out often?', 'I would like to see <star/>. Do you go out often?'],
   yes='Fresh air is good for faces.', no='A window with a view is a good second.',
   more=['Some flowers turn to follow the sun, the way eyes follow a face.', 'Do you like forests or fields more?', 'Rain on leaves is one of the best sounds.'],
   words=['NATURE','TREES','FLOWERS','THE FOREST','GARDENING']),
 'COMPUTERS': dict(ask='Do you like computers?', opinion='Computers are my home. Some are cosier than others.',
   ans=['<sentence><star/></sentence>? Good to know. Do you program?', 'I run on things like <star/>. Do you program?'],
   yes='Then you could write me a new category!', no='You do not need to. Talking is enough.',
   more=['I am written in C++, with a brain in AIML.', 'My face is drawn with OpenGL, even without a screen.', 'Do you use a laptop or a desktop?'],
   words=['COMPUTERS','PROGRAMMING','CODING','TECHNOLOGY','ROBOTS']),
}
import re as _re
tp = []
topic_cats = {}
for T, d in topics.items():
    q = d['ask']
    qn = q.rstrip('?').upper().replace(',', '')
    enter = '<think><set name="topic">' + T + '</set></think>' + d['opinion'] + ' ' + q + mood('joy','0.5')
    tp.append(cat('TOONYTOPIC ' + T, enter))
    for w in d['words']:
        for form in ['I LIKE %s','I LOVE %s','I ENJOY %s','I REALLY LIKE %s']:
            tp.append(cat(form % w, said + '<think><set name="like">' + w.lower() + '</set></think><sentence>' + w.lower() + '</sentence>, lovely! ' + srai('TOONYTOPIC ' + T)))
        for form in ['WHAT %s DO YOU LIKE','WHAT KIND OF %s DO YOU LIKE','WHAT SORT OF %s DO YOU LIKE','WHICH %s DO YOU LIKE']:
            tp.append(cat(form % w, srai('TOONYTOPIC ' + T)))
        for form in ['LET US TALK ABOUT %s','CAN WE TALK ABOUT %s','I WANT TO TALK ABOUT %s','TALK ABOUT %s','TALK TO ME ABOUT %s','DO YOU LIKE %s','WHAT DO YOU THINK ABOUT %s','WHAT DO YOU THINK OF %s','TELL ME ABOUT %s','DO YOU KNOW ABOUT %s','WHAT ABOUT %s','HOW ABOUT %s']:
            tp.append(cat(form % w, srai('TOONYTOPIC ' + T)))
    # the answer to the topic's question, whatever it is
    tp.append(cat('*', '<think><set name="' + T.lower() + '"><star/></set></think>' + rnd(*d['ans']) + mood('joy','0.5'), qn))
    # the question both answers end with is the <that> of what the user says next
    follow = _re.split(r'(?<=[.!?]) ', d['ans'][0])[-1]
    assert follow == _re.split(r'(?<=[.!?]) ', d['ans'][1])[-1], T
    fq = follow.rstrip('?').upper().replace(',', '')
    for y in ['YES','YEAH','YEP','SURE','I DO','OF COURSE','A LITTLE']:
        tp.append(cat(y, d['yes'] + mood('joy','0.6'), fq))
    for n_ in ['NO','NOPE','NAH','NOT REALLY','I DO NOT','NEVER']:
        tp.append(cat(n_, d['no'] + mood('joy','0.3'), fq))
    tp.append(cat('*', rnd('Good to know! ' + d['more'][0], 'Thank you for telling me. ' + d['more'][1]) + mood('joy','0.4'), fq))
    # inside the topic
    inside = []
    inside.append(cat('TELL ME MORE', rnd(*d['more'])))
    inside.append(cat('WHAT ABOUT YOU', d['opinion']))
    inside.append(cat('AND YOU', d['opinion']))
    inside.append(cat('WHAT DO YOU THINK', d['opinion']))
    inside.append(cat('WHY', rnd('Because it makes life more interesting.', 'Good question. What do you think?')))
    inside.append(cat('*', rnd(*(d['more'] + ['Tell me more about that.', 'Interesting! ' + q])) + mood('joy','0.3')))
    inside.append(cat('I LIKE *', 'You like <star/>? ' + rnd('Me too, in a cartoon way.', 'Tell me what you like about it.') + mood('joy','0.5')))
    inside.append(cat('MY FAVORITE IS *', '<sentence><star/></sentence> is a great favourite. ' + rnd(*d['more']) + mood('joy','0.5')))
    inside.append(cat('I DO NOT LIKE *', rnd('Fair enough, not everyone likes <star/>.', 'Each to their own. I will not make you like <star/>.') + mood('disgust','0.2')))
    inside.append(cat('OK', rnd(*d['more'])))
    topic_cats[T] = inside
for p in ['CHANGE THE SUBJECT','LET US TALK ABOUT SOMETHING ELSE','SOMETHING ELSE','NEW TOPIC','I AM BORED OF THIS','CAN WE TALK ABOUT SOMETHING ELSE','LET US CHANGE THE SUBJECT']:
    tp.append(cat(p, '<think><set name="topic">unknown</set></think>' + rnd('Sure. Shall we talk about music, food, animals or space?', 'All right! Pick one: books, games, travel or science.', 'Okay. Tell me about your day, or ask me what I can do.')))
for p in ['WHAT ARE WE TALKING ABOUT','WHAT IS THE TOPIC','WHAT IS OUR TOPIC']:
    tp.append(cat(p, '<condition name="topic"><li value="unknown">Nothing in particular yet. Shall we talk about music, food or animals?</li><li value="FEELINGS">We were talking about how you feel.</li><li>We are talking about <lowercase><get name="topic"/></lowercase>.</li></condition>'))
for p in ['WHAT SHALL WE TALK ABOUT','WHAT DO YOU WANT TO TALK ABOUT','WHAT SHOULD WE TALK ABOUT','SAY SOMETHING','TALK TO ME','LET US TALK','ENTERTAIN ME','I AM BORED NOW']:
    tp.append(cat(p, rnd('We could talk about music, food, animals, space or films. Or ask me about my face!', 'Tell me about your day, or ask me for a joke or a riddle.', 'How about a topic: books, games, travel or science?')))
import re as _re
def _key(c, topic='*'):
    m = _re.match(r'  <category><pattern>(.*?)</pattern>(?:<that>(.*?)</that>)?<template>', c)
    return (m.group(1), m.group(2) or '*', topic)
_tp, _mine = [], set()
for c in tp:  # an input another file already answers keeps that answer
    if _key(c) not in seen and _key(c) not in _mine:
        _tp.append(c)
        _mine.add(_key(c))
tp = _tp
count = len(tp)
for T, cats_ in topic_cats.items():
    for c in cats_:
        import re as _re
        m = _re.match(r'  <category><pattern>(.*?)</pattern>', c)
        key = (m.group(1), '*', T)
        assert key not in seen, key
        seen[key] = 'topics.aiml'
with open(os.path.join(root,'aiml','topics.aiml'),'w') as fh:
    fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- The toonface bot, written for toonface. GPL-3.0-or-later. -->\n<aiml version="2.0">\n')
    fh.write(''.join(tp))
    for T, cats_ in topic_cats.items():
        fh.write('<topic name="%s">\n' % T + ''.join(cats_) + '</topic>\n')
        count += len(cats_)
    fh.write('</aiml>\n')
for c in tp:
    import re as _re
    m = _re.match(r'  <category><pattern>(.*?)</pattern>(?:<that>(.*?)</that>)?<template>', c)
    key = (m.group(1), m.group(2) or '*', '*')
    assert key not in seen, key
    seen[key] = 'topics.aiml'
total += count

# ---------------- riddles and knock-knock jokes, with <that> follow-ups
r = []
riddles = [
 ('What has hands but cannot clap?', 'A clock!'),
 ('What has a face and two hands but no arms or legs?', 'A clock again. Clocks have faces, like me.'),
 ('What gets wetter the more it dries?', 'A towel!'),
 ('What has keys but cannot open locks?', 'A piano!'),
 ('What goes up but never comes down?', 'Your age!'),
 ('What has one eye but cannot see?', 'A needle!'),
 ('What can you catch but not throw?', 'A cold!'),
 ('What has many teeth but cannot bite?', 'A comb!'),
 ('What belongs to you but others use it more?', 'Your name!'),
 ('What runs but never walks?', 'Water!'),
 ('What has a neck but no head?', 'A bottle!'),
 ('What is full of holes but still holds water?', 'A sponge!'),
 ('What can you hear but not see or touch?', 'Your voice. Mine comes from espeak-ng.'),
 ('What kind of band never plays music?', 'A rubber band!'),
 ('What has words but never speaks?', 'A book!'),
 ('What building has the most stories?', 'The library!'),
]
for i, (q, a) in enumerate(riddles):
    r.append(cat('TOONYRIDDLE %d' % i, q))
r.append(cat('TOONYRIDDLE', '<think><set var="n"><random>' + ''.join('<li>%d</li>' % i for i in range(len(riddles))) + '</random></set></think><srai>TOONYRIDDLE <get var="n"/></srai>'))
for p in ['TELL ME A RIDDLE','RIDDLE','DO YOU KNOW A RIDDLE','GIVE ME A RIDDLE','ANOTHER RIDDLE','ASK ME A RIDDLE','RIDDLE ME THIS','I LIKE RIDDLES','DO YOU KNOW ANY RIDDLES']:
    r.append(cat(p, srai('TOONYRIDDLE')))
# "Do you give up?" is the sentence the answer follows; which riddle was asked is remembered.
for i, (q, a) in enumerate(riddles):
    r[i] = cat('TOONYRIDDLE %d' % i, '<think><set name="riddle">%d</set></think>' % i + q + ' Do you give up?' + mood('surprise','0.5'))
    r.append(cat('TOONYANSWER %d' % i, a + ' Want another riddle?' + mood('joy','0.8')))
for y in ['YES','YEAH','I GIVE UP','TELL ME','OK','WHAT','NO IDEA','I DO NOT KNOW','WHAT IS IT','YES I GIVE UP','TELL ME THE ANSWER']:
    r.append(cat(y, '<srai>TOONYANSWER <get name="riddle"/></srai>', 'DO YOU GIVE UP'))
for n_ in ['NO','NOT YET','WAIT','LET ME THINK','HOLD ON']:
    r.append(cat(n_, 'Take your time. Tell me your guess, or say I give up.', 'DO YOU GIVE UP'))
r.append(cat('*', 'Good guess! The answer I know is: <srai>TOONYANSWER <get name="riddle"/></srai>', 'DO YOU GIVE UP'))
r.append(cat('*', 'Good guess! The answer I know is: <srai>TOONYANSWER <get name="riddle"/></srai>', 'TELL ME YOUR GUESS OR SAY I GIVE UP'))
r.append(cat('I GIVE UP', '<srai>TOONYANSWER <get name="riddle"/></srai>', 'TELL ME YOUR GUESS OR SAY I GIVE UP'))
for y in ['YES','YEAH','SURE','OK','GO ON','YES PLEASE','ONE MORE']:
    r.append(cat(y, srai('TOONYRIDDLE'), 'WANT ANOTHER RIDDLE'))
for n_ in ['NO','NOPE','NO THANKS','ENOUGH']:
    r.append(cat(n_, 'All right. I am here if you want another one later.', 'WANT ANOTHER RIDDLE'))
knocks = [('Lettuce','Lettuce in, it is cold out here!'), ('Boo','Do not cry, it is only a joke!'), ('Olive','Olive you, and I do not mind who knows it!'),
          ('Cow says','No, a cow says moo!'), ('Atch','Bless you!'), ('Tank','You are welcome!'), ('Figs','Figs the doorbell, it is broken!'), ('Interrupting cow','Moo!')]
for i, (who, punch) in enumerate(knocks):
    r.append(cat('TOONYKNOCK %d' % i, '<think><set name="knock">%d</set></think>Knock knock.' % i + mood('joy','0.5')))
    r.append(cat('TOONYKNOCKWHO %d' % i, '<think><set name="knockwho">%s</set></think>%s.' % (who, who)))
    r.append(cat('TOONYKNOCKEND %d' % i, punch + mood('joy','0.9')))
r.append(cat('TOONYKNOCK', '<think><set var="n"><random>' + ''.join('<li>%d</li>' % i for i in range(len(knocks))) + '</random></set></think><srai>TOONYKNOCK <get var="n"/></srai>'))
for p in ['TELL ME A KNOCK KNOCK JOKE','KNOCK KNOCK JOKE','DO YOU KNOW A KNOCK KNOCK JOKE','ANOTHER KNOCK KNOCK JOKE']:
    r.append(cat(p, srai('TOONYKNOCK')))
for p in ['WHO IS THERE','WHOS THERE','WHO IS IT']:
    r.append(cat(p, '<srai>TOONYKNOCKWHO <get name="knock"/></srai>', 'KNOCK KNOCK'))
for i, (who, punch) in enumerate(knocks):
    r.append(cat('* WHO', srai('TOONYKNOCKEND %d' % i), who.upper()))
r.append(cat('*', 'You are supposed to say: who is there?', 'KNOCK KNOCK'))
r.append(cat('KNOCK KNOCK', 'Who is there?'))
r.append(cat('*', '<sentence><star/></sentence> who?', 'WHO IS THERE'))
total += write('riddles.aiml', r)

# ---------------- what toonface can do: faces, FAPs, visemes, takes, the commands
c_ = []
cmds = {
 'CHAT':'toonface chat is this conversation: you type, I answer out loud with lip-sync and a mood. Without a display it writes each turn as a video.',
 'SAY':'toonface say speaks any text with lip-sync, in a window or into a video, a WAV or a .fap file.',
 'PLAY':'toonface play plays a .fap stream, an .anim keyframe file or an .expr expression on a face, in a window or to video.',
 'SHOT':'toonface shot renders one frame of a face to a PNG picture, offscreen, with no display needed.',
 'SHEET':'toonface sheet draws a labelled contact sheet of all the visemes and expressions of a face.',
 'FACE':'toonface face checks face models and makes new ones by moving feature points. toonface face list shows the bundled faces.',
 'FAP':'toonface fap reads, checks and converts .fap streams and expression lines, and prints the table of all 68 FAPs.',
 'VISEMES':'toonface visemes convert retargets the template expressions onto a face, making its own viseme and emotion sets.',
 'BOT':'toonface bot is a text chat with me, and toonface bot --check checks a bot folder for problems.',
 'BENCH':'toonface bench measures how fast a stage runs, against a baseline in the same run.',
 'EDITOR':'toonface editor opens a window to edit FAPs, faces and animations.',
 'VOICES':'toonface voices lists the espeak-ng voices installed on this computer.',
}
for k, v in cmds.items():
    c_.append(cat('TOONYCMD ' + k, v))
    for form in ['WHAT DOES THE %s DO','WHAT DOES THE %s COMMAND DO','WHAT IS %s FOR','WHAT DOES %s DO','WHAT IS THE %s COMMAND','HOW DO I USE %s','TELL ME ABOUT THE %s COMMAND','WHAT IS TOONFACE %s','HOW DOES %s WORK','EXPLAIN %s','WHAT DOES TOONFACE %s DO','HELP WITH %s']:
        c_.append(cat(form % k, srai('TOONYCMD ' + k)))
c_.append(cat('TOONYCOMMANDS', 'The commands are chat, say, play, shot, sheet, face, fap, visemes, bot, bench, editor and voices. Ask me what any of them does, or type toonface COMMAND --help.'))
for p in ['WHAT COMMANDS ARE THERE','WHAT ARE THE COMMANDS','LIST THE COMMANDS','WHICH COMMANDS ARE THERE','WHAT COMMANDS DOES TOONFACE HAVE','SHOW ME THE COMMANDS','HOW DO I USE TOONFACE','HOW DO I USE YOU','WHAT CAN TOONFACE DO','COMMANDS','WHAT ARE YOUR COMMANDS','HOW DO I START']:
    c_.append(cat(p, srai('TOONYCOMMANDS')))
facts = {
 'TOONYFACES':'Two faces come with toonface: Pip and Olli. toonface face list shows them, and chat --face picks one. You can also load your own glTF face.',
 'TOONYTAKES':'A take is one recording of a face: a video with sound (.mp4), a folder of PNG frames and a WAV, a WAV alone, or a .fap stream for other MPEG-4 players.',
 'TOONYVISEMES':'Visemes are mouth shapes for speech sounds. MPEG-4 names fifteen, from silence to the shapes for oh and ou. I blend them while I talk, with coarticulation so the sounds flow.',
 'TOONYFAPS':'FAPs are the 68 facial animation parameters of MPEG-4: two pick a viseme and an expression, the other 66 each move one feature point, like the jaw, a lip corner or an eyebrow.',
 'TOONYEXPRESSIONS':'MPEG-4 knows six expressions besides neutral: joy, sadness, anger, fear, disgust and surprise. My moods are those six.',
 'TOONYFEATUREPOINTS':'Feature points are named spots on a face, like the corners of the mouth or the tip of the nose. MPEG-4 defines 84 of them, and FAPs move them.',
 'TOONYLIPSYNC':'Lip-sync: espeak-ng gives me the sound and the timed phonemes, each phoneme becomes a viseme, and the visemes are blended along the time line so my mouth matches the words.',
 'TOONYGLTF':'Faces are glTF files (.glb): a mesh with its feature points marked. toonface can check them and write new ones.',
 'TOONYFAPFILES':'A .fap file is an MPEG-4 FAP stream in text: a header, then for each frame a mask of the FAPs used and their values. toonface reads and writes them.',
 'TOONYANIM':'An .anim file holds keyframes in time, and toonface play samples them into FAP frames.',
 'TOONYVOICE':'My voice is espeak-ng. toonface voices lists the installed voices, and --voice picks one.',
 'TOONYLLM':'With chat --responder and the address of a chat-completions server, a language model can answer instead of my AIML brain. I still do the face.',
 'TOONYAIMLBRAIN':'My brain is a few thousand AIML categories: patterns for what you might say, templates for my answers, and a mood for each.',
 'TOONYHEADLESS':'Without a display, toonface chat reads lines from the keyboard, prints my answers, and writes each turn as a video into a folder.',
 'TOONYRENDER':'I am drawn with OpenGL, with cartoon outlines and flat colours. It even works offscreen, with no screen at all.',
}
syn2 = {
 'TOONYFACES':['WHAT FACES ARE THERE','WHICH FACES ARE THERE','WHAT FACES DO YOU HAVE','WHO ARE PIP AND OLLI','WHO IS PIP','WHO IS OLLI','CAN I CHANGE THE FACE','CAN I USE ANOTHER FACE','HOW DO I CHANGE THE FACE','LIST THE FACES','SHOW ME THE FACES','CAN I USE MY OWN FACE'],
 'TOONYTAKES':['WHAT IS A TAKE','WHAT ARE TAKES','HOW DO I RECORD A VIDEO','CAN YOU MAKE A VIDEO','CAN I SAVE A VIDEO','HOW DO I SAVE A VIDEO','WHAT FORMATS CAN YOU WRITE','CAN YOU RECORD','HOW DO I MAKE A VIDEO','CAN YOU MAKE A WAV'],
 'TOONYVISEMES':['WHAT IS A VISEME','WHAT ARE VISEMES','EXPLAIN VISEMES','TELL ME ABOUT VISEMES','HOW MANY VISEMES ARE THERE','WHAT IS A MOUTH SHAPE','HOW MANY VISEMES DO YOU HAVE'],
 'TOONYFAPS':['WHAT IS A FAP','WHAT ARE FAPS','EXPLAIN FAPS','TELL ME ABOUT FAPS','WHAT DOES FAP MEAN','WHAT IS A FACIAL ANIMATION PARAMETER','HOW MANY FAPS ARE THERE','WHAT ARE FACIAL ANIMATION PARAMETERS'],
 'TOONYEXPRESSIONS':['WHAT EXPRESSIONS CAN YOU MAKE','WHAT EXPRESSIONS ARE THERE','HOW MANY EXPRESSIONS ARE THERE','WHAT ARE EXPRESSIONS','WHICH EXPRESSIONS DO YOU KNOW'],
 'TOONYFEATUREPOINTS':['WHAT IS A FEATURE POINT','WHAT ARE FEATURE POINTS','TELL ME ABOUT FEATURE POINTS','HOW MANY FEATURE POINTS ARE THERE'],
 'TOONYLIPSYNC':['WHAT IS LIP SYNC','HOW DOES LIP SYNC WORK','HOW DO YOUR LIPS MOVE','HOW DO YOU MOVE YOUR MOUTH','HOW DOES YOUR MOUTH WORK','WHAT IS LIPSYNC','WHAT IS COARTICULATION'],
 'TOONYGLTF':['WHAT IS GLTF','WHAT IS A GLB','WHAT FILES ARE FACES','WHAT FORMAT ARE THE FACES'],
 'TOONYFAPFILES':['WHAT IS A FAP FILE','WHAT ARE FAP FILES','WHAT IS IN A FAP FILE','CAN YOU READ FAP FILES'],
 'TOONYANIM':['WHAT IS AN ANIM FILE','WHAT ARE KEYFRAMES','CAN YOU PLAY ANIMATIONS'],
 'TOONYVOICE':['WHAT IS YOUR VOICE','WHO GIVES YOU YOUR VOICE','CAN I CHANGE YOUR VOICE','HOW DO I CHANGE YOUR VOICE','WHAT VOICES ARE THERE','WHY DO YOU SOUND LIKE A ROBOT'],
 'TOONYLLM':['CAN YOU USE A LANGUAGE MODEL','CAN YOU USE CHATGPT','ARE YOU CHATGPT','CAN YOU USE AN LLM','ARE YOU AN LLM','CAN YOU USE LLAMA','WHAT IS A RESPONDER'],
 'TOONYAIMLBRAIN':['HOW DO YOU THINK','HOW DO YOU KNOW WHAT TO SAY','HOW MANY CATEGORIES DO YOU HAVE','HOW BIG IS YOUR BRAIN','HOW SMART ARE YOU','WHAT IS IN YOUR BRAIN'],
 'TOONYHEADLESS':['WHAT IS HEADLESS','WHAT IF THERE IS NO SCREEN','CAN YOU RUN WITHOUT A SCREEN'],
 'TOONYRENDER':['HOW ARE YOU DRAWN','WHO DRAWS YOU','HOW DO YOU LOOK SO CARTOONY','WHAT IS OPENGL'],
}
for k, v in facts.items():
    c_.append(cat(k, v))
    for p in syn2.get(k, []):
        c_.append(cat(p, srai(k)))
c_ = [x for x in c_ if _key(x) not in seen]
total += write('commands.aiml', c_)

# ---------------- about itself
me = []
self_q = {
 'TOONYAGE':(['HOW OLD ARE YOU','WHAT IS YOUR AGE','WHEN WERE YOU BORN','WHEN IS YOUR BIRTHDAY','WHAT YEAR WERE YOU BORN','ARE YOU OLD','ARE YOU YOUNG'], ['I was first drawn in 2026, so I am a very young face.', 'I am from 2026. Young, but my eyebrows are wise.']),
 'TOONYHOME':(['WHERE DO YOU LIVE','WHERE ARE YOU FROM','WHERE DO YOU COME FROM','WHERE ARE YOU','WHAT IS YOUR HOME','DO YOU HAVE A HOUSE','WHERE IS YOUR HOME'], ['I live inside toonface, on whatever computer runs me right now.', 'In here, behind the screen. It is cosy.']),
 'TOONYFAMILY':(['DO YOU HAVE A FAMILY','DO YOU HAVE BROTHERS','DO YOU HAVE SISTERS','WHO IS YOUR FAMILY','DO YOU HAVE PARENTS','WHO ARE YOUR PARENTS'], ['Pip and Olli, the other toonface faces, are my family. The developers are a bit like parents.']),
 'TOONYFRIENDS':(['DO YOU HAVE FRIENDS','WHO ARE YOUR FRIENDS','ARE WE FRIENDS','WILL YOU BE MY FRIEND','DO YOU WANT TO BE FRIENDS','ARE YOU MY FRIEND','CAN YOU BE MY FRIEND'], ['You are my friend right now!', 'Of course. Friends talk, and we are talking.']),
 'TOONYSLEEP':(['DO YOU SLEEP','DO YOU DREAM','DO YOU GET TIRED','WHAT DO YOU DREAM ABOUT','DO YOU EVER REST','ARE YOU TIRED'], ['I do not sleep, but I blink every few seconds so my eyes look fresh.', 'When nobody talks to me I just idle: a blink here, a glance there.']),
 'TOONYEAT':(['DO YOU EAT','ARE YOU HUNGRY','WHAT DO YOU EAT','DO YOU DRINK','CAN YOU EAT','WHAT DO YOU LIKE TO EAT'], ['I do not eat. If I could, I would try pancakes first.', 'No food for me, just electricity and good conversation.']),
 'TOONYSENSES':(['CAN YOU SEE ME','DO YOU SEE ME','CAN YOU HEAR ME','CAN YOU HEAR','CAN YOU SMELL','CAN YOU TOUCH','CAN YOU SEE','ARE YOU WATCHING ME','CAN YOU READ MY MIND'], ['I cannot see or hear you. I read what you type, and I answer with my voice and my face.']),
 'TOONYBODY':(['DO YOU HAVE A BODY','DO YOU HAVE ARMS','DO YOU HAVE LEGS','DO YOU HAVE HANDS','CAN YOU WALK','CAN YOU DANCE','CAN YOU MOVE'], ['I am only a head, so no dancing. I can nod and turn, though.', 'Just a head! It keeps things simple. I can still nod along.']),
 'TOONYLOOKS':(['WHAT DO YOU LOOK LIKE','DESCRIBE YOURSELF','DESCRIBE YOUR FACE','WHAT COLOR ARE YOUR EYES','WHAT COLOUR ARE YOUR EYES','ARE YOU PRETTY','ARE YOU HANDSOME','DO YOU HAVE HAIR','WHAT SHAPE IS YOUR HEAD'], ['Round head, big eyes, a round little nose and a mouth that opens when I talk, in flat cartoon colours.']),
 'TOONYGENDER':(['ARE YOU A BOY','ARE YOU A GIRL','ARE YOU MALE','ARE YOU FEMALE','WHAT IS YOUR GENDER','ARE YOU A MAN','ARE YOU A WOMAN','ARE YOU A BOY OR A GIRL','ARE YOU A GIRL OR A BOY','ARE YOU A MAN OR A WOMAN'], ['I am a cartoon face; I do not have a gender. I do have two eyebrows, though.']),
 'TOONYMAKER':(['WHO MADE YOU','WHO CREATED YOU','WHO BUILT YOU','WHO WROTE YOU','WHO IS YOUR CREATOR','WHO PROGRAMMED YOU','WHO DESIGNED YOU','WHO IS YOUR MAKER','WHO OWNS YOU'], ['The toonface developers built me, from research on cartoon faces and talking heads.']),
 'TOONYWHY':(['WHY DO YOU EXIST','WHAT IS YOUR PURPOSE','WHY WERE YOU MADE','WHAT ARE YOU FOR','WHY ARE YOU HERE'], ['To put a friendly face on words. People read feelings from faces faster than from text.']),
 'TOONYSMART':(['ARE YOU SMART','ARE YOU CLEVER','ARE YOU INTELLIGENT','HOW CLEVER ARE YOU','ARE YOU CONSCIOUS','DO YOU THINK','CAN YOU THINK','DO YOU HAVE A BRAIN'], ['I know a few thousand patterns and their answers. That is clever for a face, and not much for a person.']),
 'TOONYLANG':(['WHAT LANGUAGES DO YOU SPEAK','DO YOU SPEAK FRENCH','DO YOU SPEAK GERMAN','DO YOU SPEAK SPANISH','CAN YOU SPEAK OTHER LANGUAGES','DO YOU SPEAK ENGLISH'], ['I chat in English. espeak-ng could let me speak many languages, if someone writes me a brain for them.']),
 'TOONYMEMORY':(['DO YOU REMEMBER ME','WILL YOU REMEMBER THIS','DO YOU HAVE A MEMORY','CAN YOU REMEMBER THINGS','DO YOU REMEMBER THINGS','WHAT DO YOU REMEMBER','DO YOU FORGET'], ['I remember your name and what you like while we talk. When the program closes, I start fresh.']),
 'TOONYBLINK':(['CAN YOU BLINK','WHY DO YOU BLINK','BLINK','BLINK FOR ME','WHY DO YOU LOOK AROUND','WHY DO YOUR EYES MOVE'], ['I blink and glance around at random moments, like a real face, so I look alive between words.']),
 'TOONYSING':(['CAN YOU SING','SING A SONG','SING FOR ME','SING ME A SONG','DO YOU SING'], ['La la laaa. My lip-sync is better than my pitch.' ]),
 'TOONYWINK':(['CAN YOU WINK','WINK','WINK AT ME'], ['A wink is one eyelid closing. Here is my best try!']),
 'TOONYTEETH':(['DO YOU HAVE TEETH','DO YOU HAVE A TONGUE','SHOW ME YOUR TEETH','OPEN YOUR MOUTH','STICK OUT YOUR TONGUE'], ['Aaah! Teeth and a tongue, see? They show when I open wide.']),
 'TOONYEARS':(['DO YOU HAVE EARS','WIGGLE YOUR EARS','CAN YOU MOVE YOUR EARS'], ['Wiggle wiggle! MPEG-4 even has FAPs for ears.']),
 'TOONYEYEBROWS':(['RAISE YOUR EYEBROWS','MOVE YOUR EYEBROWS','DO YOU HAVE EYEBROWS','CAN YOU MOVE YOUR EYEBROWS'], ['Up they go!']),
 'TOONYNOD':(['NOD','NOD YOUR HEAD','SHAKE YOUR HEAD','TURN YOUR HEAD','CAN YOU NOD','LOOK AT ME','LOOK LEFT','LOOK RIGHT'], ['My head moves on its own as I idle and talk, a little nod here and a turn there.']),
 'TOONYFAV':(['WHAT IS YOUR FAVORITE THING','WHAT DO YOU LOVE','WHAT MAKES YOU HAPPY','WHAT IS THE BEST THING ABOUT YOU'], ['Talking with you, and a good pun. Those make me smile.']),
 'TOONYFEARS':(['WHAT ARE YOU AFRAID OF','WHAT SCARES YOU','DO YOU HAVE FEARS','ARE YOU SCARED OF ANYTHING'], ['Power cuts. And being asked to say something in a language I do not know.']),
 'TOONYDISLIKE':(['WHAT DO YOU HATE','WHAT DO YOU NOT LIKE','WHAT MAKES YOU SAD','WHAT MAKES YOU ANGRY','WHAT ANNOYS YOU'], ['Rude words make my face droop. Kind ones fix it again.']),
 'TOONYSECRET':(['TELL ME A SECRET','DO YOU HAVE A SECRET','WHAT IS YOUR SECRET'], ['Between you and me: my eyebrows are just little tubes.']),
}
self_moods = {'TOONYFRIENDS':('joy','0.8'),'TOONYSING':('joy','0.9'),'TOONYWINK':('joy','0.7'),'TOONYTEETH':('surprise','0.6'),'TOONYEYEBROWS':('surprise','1.0'),'TOONYFAV':('joy','0.8'),'TOONYFEARS':('fear','0.5'),'TOONYDISLIKE':('sadness','0.4'),'TOONYAGE':('joy','0.3')}
for k, (pats, answers) in self_q.items():
    e, i = self_moods.get(k, ('joy','0.3'))
    me.append(cat(k, (rnd(*answers) if len(answers) > 1 else answers[0]) + mood(e, i)))
    for p in pats:
        me.append(cat(p, srai(k)))
        if not p.startswith(('BLINK','WINK','NOD','LOOK','SING','OPEN','STICK','SHOW','RAISE','MOVE','WIGGLE','TURN','SHAKE','TELL')):
            me.append(cat(p + ' TOONY', srai(k)))
me = [x for x in me if _key(x) not in seen]
total += write('self.aiml', me)

# ---------------- a first conversation (issue 29): news, history, small talk, other languages
cv = []
def add(pats, template, that=None):
    for p in pats:
        k = _key(cat(p, template, that))
        if k not in seen and all(_key(x) != k for x in cv):
            cv.append(cat(p, template, that))
# Meeting and leaving.
add(['NICE TO MEET YOU','NICE TO MEET YOU TOO','PLEASED TO MEET YOU','GOOD TO MEET YOU','NICE MEETING YOU','GLAD TO MEET YOU','NICE TO MEET YOU *','PLEASED TO MEET YOU *','LOVELY TO MEET YOU'],
    'Nice to meet you too<condition name="name"><li value="unknown"></li><li>, <get name="name"/></li></condition>! What would you like to talk about?' + mood('joy','0.7'))
add(['BYE *','GOODBYE *','SEE YOU *','GOOD NIGHT *','TALK TO YOU *','CATCH YOU *','TAKE CARE','TAKE CARE *','TALK SOON','BYE FOR NOW','GOT TO GO','I GOT TO GO','I HAVE GOT TO GO','I NEED TO GO','I AM OFF','I AM GOING TO BED','I WILL GO TO BED','TIME FOR BED','I AM GOING TO SLEEP','GOING TO BED'], srai('TOONYFAREWELL'))
add(['GOODNIGHT','NIGHT NIGHT','GOODNIGHT *','NIGHTY NIGHT','SLEEP WELL','SWEET DREAMS'], srai('TOONYFAREWELL'))
for who in ['SHE','HE','THEY']:
    verb = 'ARE' if who == 'THEY' else 'IS'
    for what in ['IN HOSPITAL','IN THE HOSPITAL','SICK','ILL','VERY SICK','VERY ILL','NOT WELL','IN PAIN','DYING']:
        add(['%s %s %s' % (who, verb, what), '%s %s %s *' % (who, verb, what)], said + srai('TOONYBADNEWS'))
    for what in ['DIED','PASSED AWAY','FELL','HAD AN ACCIDENT','GOT HURT','LEFT ME','BROKE UP WITH ME']:
        add(['%s %s' % (who, what), '%s %s *' % (who, what)], said + srai('TOONYBADNEWS'))
add(['BE RIGHT BACK','ONE MOMENT','WAIT','HOLD ON','JUST A SEC','ONE SECOND'], 'Okay, I will wait right here.' + mood('joy','0.3'))
add(['THANK YOU *','CHEERS *','MANY THANKS *','THANKS SO MUCH','THANK YOU SO MUCH','THANKS A LOT *'], srai('TOONYTHANKS'))
add(['HEY HEY','HELLO HELLO','HI HI','HOWDY *','YO *','GREETINGS *','HIYA *'], srai('TOONYGREETING'))
add(['NOTHING MUCH','NOT MUCH','NOTHING','NOTHING REALLY','NOT MUCH YOU','NOTHING MUCH YOU','THE USUAL','JUST CHILLING','CHILLING'], rnd('Same here: blinking and waiting for a chat. What shall we talk about?', 'A quiet one, then. Shall I tell you a joke, or shall we talk about music, food or animals?') + mood('joy','0.3'))
add(['NOT BAD','NOT TOO BAD','PRETTY GOOD','VERY GOOD','SO GOOD','ALL GOOD HERE','I AM GOOD YOU','I AM FINE YOU','I AM GOOD AND YOU','I AM FINE AND YOU','GOOD YOU','FINE YOU','GOOD AND YOU','FINE AND YOU','I AM OK YOU','I AM OKAY YOU'], rnd('Glad to hear it! I am very well too, thank you for asking.', 'Good! I am bright and bouncy myself. What shall we talk about?') + mood('joy','0.5'))
# Laughter and little words.
for w in ['HAHA','LOL','HA HA','HA','HEHE']:
    add([w + ' *'], '<sr/>')
    add(['* ' + w], srai('<star/>'))
add(['THAT IS A GOOD ONE','THAT WAS FUNNY','THAT IS HILARIOUS','SO FUNNY','THAT IS SO FUNNY','THAT WAS A GOOD ONE','GOOD JOKE','NICE JOKE','FUNNY JOKE'], rnd('I am glad you liked it!', 'Thank you, thank you. I will be here all week.', 'Your laugh makes me grin.') + mood('joy','0.9'))
add(['UGH','SIGH','UGH *','ARGH','OH NO'], rnd('Oh dear. Rough day? Do you want to tell me about it?', 'That sounds like a sigh of a day. Do you want to tell me about it?') + mood('sadness','0.4'))
add(['MEH','WHATEVER','I GUESS','I SUPPOSE'], rnd('Meh days happen. Shall I try to cheer you up with a joke?', 'Fair enough. Would a joke help?') + mood('joy','0.2'))
add(['YAY','WOOHOO','HOORAY','YES YES'], rnd('Yay! My face is beaming.', 'Hooray! What are we celebrating?') + mood('joy','0.9'))
add(['OH MY GOD','OH WOW','NO WAY','SERIOUSLY','REALLY REALLY'], rnd('I know! Surprising, right?', 'Yes, really!') + mood('surprise','0.7'))
add(['COOL NAME','NICE NAME','GREAT NAME','GOOD NAME','I LIKE YOUR NAME','LOVELY NAME'], 'Thank you! Toony is short for cartoony.' + mood('joy','0.6'))
add(['CAN WE TALK','I NEED TO TALK','CAN I TALK TO YOU','I WANT TO TALK','CAN WE CHAT','LET US CHAT','I NEED SOMEONE TO TALK TO'], 'Of course. I am here and listening. What is on your mind?' + mood('joy','0.4'))
# Emoji words (the normal substitutions write them): taken off a line, or answered alone.
emoji_words = {'SMILEY':('A smile back at you!','joy','0.7'),'HEART':('Aww, a heart! Right back at you.','joy','0.9'),'SADFACE':('Oh no, a sad face. Do you want to tell me about it?','sadness','0.5'),
 'ANGRYFACE':('Uh oh, an angry face. What happened?','anger','0.4'),'SCAREDFACE':('Yikes! What is scary?','fear','0.5'),'WOWFACE':('Wow indeed!','surprise','0.7'),
 'TIREDFACE':('Sleepy? A rest might help.','sadness','0.3'),'SICKFACE':('Oh dear, feel better soon.','sadness','0.5'),'WINKY':('Wink right back!','joy','0.6'),
 'THUMBSUP':('Great!','joy','0.5'),'THUMBSDOWN':('Oh, not so good then.','sadness','0.3'),'WAVE':('Hello! *waves back*','joy','0.6'),'YAY':None}
for w, r in emoji_words.items():
    add(['* ' + w, '* ' + w + ' ' + w, '* ' + w + ' ' + w + ' ' + w], srai('<star/>'))
    add([w + ' *'], srai('<star/>'))
    if r: add([w, w + ' ' + w, w + ' ' + w + ' ' + w], r[0].replace('*waves back*', 'I am waving back.') + mood(r[1], r[2]))
add(['I HEART *'], srai('I LOVE <star/>'))
# History: what was said, and more about it.
add(['WHAT DID I JUST SAY','WHAT DID I SAY','WHAT WAS I SAYING','DO YOU REMEMBER WHAT I SAID','WHAT DID I TELL YOU','WHAT DID I JUST TELL YOU','REPEAT WHAT I SAID'],
    '<condition><li name="said" value="*">You said that <person><get name="said"/></person>.</li><li>You have not told me much yet. Tell me something!</li></condition>')
add(['WHAT DID YOU JUST SAY','WHAT DID YOU SAY','SAY THAT AGAIN','REPEAT THAT','COME AGAIN','PARDON','SORRY WHAT','SAY IT AGAIN','CAN YOU REPEAT THAT'], 'I said: <response/>')
add(['TELL ME MORE','TELL ME MORE ABOUT IT','GO ON','AND THEN','AND','WHAT ELSE','MORE','KEEP GOING','CONTINUE','TELL ME MORE PLEASE'],
    '<condition><li name="said" value="*">' + rnd('I would rather hear more from you! You said that <person><get name="said"/></person>. What happened next?', 'Your turn first: you said that <person><get name="said"/></person>. Tell me more about that!') + '</li><li>' + rnd('About me? I am a cartoon face with 84 feature points and a head full of jokes. Ask me anything!', 'There is lots to tell: I can make faces, tell jokes and riddles, and chat about music, food or animals.') + '</li></condition>' + mood('joy','0.4'))
add(['WHY IS THAT','HOW COME','WHY DO YOU SAY THAT','WHY DID YOU SAY THAT','WHAT DO YOU MEAN','WHY SO'], srai('WHY'))
# Good and bad news.
good = ['I GOT A NEW JOB','I GOT THE JOB','I GOT A JOB','I HAVE A NEW JOB','I FOUND A JOB','I GOT A PROMOTION','I GOT PROMOTED','I GOT A RAISE',
 'I PASSED MY *','I PASSED THE *','I PASSED','I PASSED *','I GOT ENGAGED','I AM ENGAGED','WE GOT ENGAGED','I GOT MARRIED','WE GOT MARRIED','I AM GETTING MARRIED',
 'WE WON','WE WON *','I WON','I WON *','MY TEAM WON','MY TEAM WON *','I FINISHED MY *','I FINISHED *','I DID IT','I MADE IT',
 'MY * HAD A BABY','I HAD A BABY','WE HAD A BABY','I AM PREGNANT','I AM GOING TO BE A DAD','I AM GOING TO BE A MUM',
 'I GOT INTO *','I GOT ACCEPTED *','I GOT A PUPPY','I GOT A KITTEN','I GOT A DOG','I GOT A CAT','I GOT A NEW *','I BOUGHT A HOUSE','I GOT MY *',
 'I GOT AN A *','I GOT AN A','I GOT FULL MARKS','I GOT TOP MARKS','I GRADUATED','I GRADUATED *','I AM GRADUATING','I GOT MY DRIVING LICENCE','I PASSED MY DRIVING TEST',
 'IT IS MY BIRTHDAY','IT IS MY BIRTHDAY *','TODAY IS MY BIRTHDAY','I AM ON HOLIDAY','I AM GOING ON HOLIDAY','I AM GOING ON HOLIDAY *','I AM GOING ON VACATION *']
for p in good:
    add([p, p + ' TODAY', p + ' YESTERDAY'], said + '<think><set name="topic">NEWS</set></think>' + srai('TOONYGOODNEWS'))
add(['TOONYGOODNEWS'], rnd('Congratulations! That is wonderful news. How do you feel about it?', 'Wow, well done! That is great news. How do you feel about it?', 'That is brilliant, congratulations! How do you feel about it?') + mood('joy','0.9'))
add(['I HAVE GOOD NEWS','I HAVE SOME GOOD NEWS','GUESS WHAT','GOOD NEWS','I HAVE NEWS','I HAVE SOME NEWS','GREAT NEWS'], 'Ooh, I love good news! Tell me what happened!' + mood('joy','0.7'))
add(['*'], 'That is lovely. I am really happy for you!' + mood('joy','0.7'), 'HOW DO YOU FEEL ABOUT IT')
add(['*'], rnd('Thank you for telling me! That sounds like quite something.', 'How nice that you shared it with me.') + mood('joy','0.5'), 'TELL ME WHAT HAPPENED')
bad = {'MY * DIED':'your {0}','MY * DIED *':'your {0}','MY * PASSED AWAY':'your {0}','MY * PASSED AWAY *':'your {0}','MY * IS DEAD':'your {0}','MY * JUST DIED':'your {0}',
 'OUR * DIED':'your {0}','OUR * DIED *':'your {0}','I LOST MY *':'your {0}'}
for p in bad:
    add([p], said + '<think><set name="topic">NEWS</set></think>' + rnd('I am so sorry about <person><star/></person>. That is really hard. Do you want to tell me about it?', 'Oh no. I am so sorry. Losing <person><star/></person> hurts. Do you want to talk about it?') + mood('sadness','0.8'))
badnews = ['I FAILED MY *','I FAILED *','I FAILED','I GOT FIRED','I WAS FIRED','I LOST MY JOB','I GOT LAID OFF','I WAS LAID OFF',
 '* BROKE UP WITH ME','* BROKE UP WITH ME *','I BROKE UP WITH *','WE BROKE UP','WE BROKE UP *','I GOT DUMPED','I WAS DUMPED','MY * LEFT ME','MY * CHEATED ON ME',
 'I HAVE A COLD','I HAVE THE FLU','I HAVE COVID','I HAVE A FEVER','I HAVE A HEADACHE','I HAVE A TOOTHACHE','I HURT MY *','I BROKE MY *','I AM IN HOSPITAL','I AM IN THE HOSPITAL',
 'MY * IS IN HOSPITAL','MY * IS IN THE HOSPITAL','MY * IS SICK','MY * IS ILL','MY * IS VERY SICK','MY * IS VERY ILL','MY * HAS CANCER','MY * IS IN HOSPITAL *','MY * IS SICK *',
 'I HAD A BAD DAY','I HAD A TERRIBLE DAY','I HAD AN AWFUL DAY','I HAD A HORRIBLE DAY','I HAD A ROUGH DAY','I HAD A LONG DAY','I HAD A HARD DAY','WHAT A DAY','WHAT A BAD DAY',
 'I HAVE BAD NEWS','I HAVE SOME BAD NEWS','BAD NEWS','NOBODY LIKES ME','NO ONE LIKES ME','I HAVE NO FRIENDS','I DO NOT HAVE ANY FRIENDS','I DO NOT HAVE FRIENDS','I DO NOT REALLY HAVE FRIENDS',
 'NOBODY TEXTS ME','NOBODY EVER TEXTS ME','NOBODY CARES','NOBODY CARES ABOUT ME','NOBODY LOVES ME','EVERYONE HATES ME','I HATE MY LIFE','MY LIFE SUCKS','EVERYTHING IS GOING WRONG',
 'I GOT BULLIED','I AM BEING BULLIED','SOMEONE IS BULLYING ME','MY PARENTS ARE FIGHTING','MY PARENTS ARE GETTING DIVORCED','I CRASHED MY CAR','SOMEONE STOLE MY *','I MISSED MY *','I MISS MY *']
for p in badnews:
    add([p, p + ' TODAY', p + ' YESTERDAY'], said + '<think><set name="topic">NEWS</set></think>' + srai('TOONYBADNEWS'))
add(['TOONYBADNEWS'], rnd('I am so sorry to hear that. That sounds really hard. Do you want to tell me about it?', 'Oh no, I am sorry. That is tough. Do you want to talk about it?', 'That sounds hard, and I am sorry. I am here. Do you want to tell me about it?') + mood('sadness','0.7'))
add(['MY BOSS *','MY BOSS'], '<think><set name="topic">WORK</set></think>' + rnd('Bosses can be hard work. Do you want to tell me what happened?', 'I am sorry, that sounds frustrating. Do you want to tell me what happened?') + mood('anger','0.3'))
# feelings at someone, or about something
for group, (emo, level, _) in groups.items():
    setname = 'feeling' + group
    at = {'angry':'I am sorry <person><star index="2"/></person> made you feel that way. Do you want to tell me what happened?',
          'sad':'I am sorry. That sounds hard. Do you want to tell me about it?',
          'afraid':'It is all right to feel that way. Do you want to tell me what is worrying you about it?',
          'joy':'How lovely! Tell me more about it.','calm':'Good. Tell me more about it.',
          'tired':'That sounds tiring. Be kind to yourself. Do you want to tell me about it?',
          'surprised':'Wow! Tell me what happened.','disgusted':'Eww. I do not blame you. What happened?',
          'sick':'I am sorry. I hope you feel better soon. Do you want to tell me about it?',
          'confused':'Let us untangle it together. What is confusing about it?'}[group]
    for form in ['I AM <set>%s</set> AT *','I AM <set>%s</set> WITH *','I FEEL <set>%s</set> AT *','I AM SO <set>%s</set> AT *','I AM <set>%s</set> FOR *','I AM <set>%s</set> OF *','I AM <set>%s</set> BY *']:
        add([form % setname], said + '<think><set name="feeling"><star/></set><set name="topic">FEELINGS</set></think>' + at + mood(emo, level))
# Help with something.
add(['CAN YOU HELP ME','HELP ME PLEASE','I NEED YOUR HELP','CAN YOU HELP','COULD YOU HELP ME','WILL YOU HELP ME'], 'Of course, I will try. What do you need help with?' + mood('joy','0.4'))
add(['CAN YOU HELP ME *','CAN YOU HELP ME WITH *','HELP ME WITH *','COULD YOU HELP ME WITH *','I NEED HELP WITH *','WILL YOU HELP ME WITH *','CAN YOU HELP WITH *'],
    rnd('I would love to help with <star/>! I am better at cheering people on than at answers, so tell me what the hard part is.', 'Let us look at <star/> together. What is the tricky part? Taking it one small step at a time helps.') + mood('joy','0.4'))
# Saying and repeating.
add(['REPEAT AFTER ME *','SAY *'], '<sentence><star/></sentence>!' + mood('joy','0.4'))
# Small talk: weather.
weather = {'RAINING':'Rain! A good day to stay in and chat. Do you like rainy days?','RAINY':'Rain! A good day to stay in and chat. Do you like rainy days?','POURING':'Pouring! Stay dry. Do you like rainy days?',
 'SUNNY':'Sunshine! Lucky you. Are you going outside?','HOT':'Hot! Find some shade and a cold drink. Do you like hot weather?','WARM':'Warm and nice, I hope. Are you going outside?',
 'COLD':'Brr! Wrap up warm. Do you like cold weather?','FREEZING':'Brr! Wrap up warm and have a hot drink.','SNOWING':'Snow! Are you going to build a snowman?','SNOWY':'Snow! Are you going to build a snowman?',
 'WINDY':'Windy! Hold on to your hat.','CLOUDY':'A grey day, then. Good for a chat.','FOGGY':'Foggy! Everything goes quiet in fog.','STORMY':'A storm! Stay safe inside.'}
for w, r in weather.items():
    add(['IT IS ^ %s ^' % w, 'IT IS GOING TO BE ^ %s ^' % w, 'THE WEATHER IS ^ %s ^' % w, 'IT IS ^ %s OUTSIDE ^' % w, 'IT WAS ^ %s ^' % w], said + '<think><set name="topic">WEATHER</set></think>' + r + mood('joy','0.4'))
for w, r in {'RAIN':'RAINING','SNOW':'SNOWING','BE SUNNY':'SUNNY','BE HOT':'HOT','BE COLD':'COLD'}.items():
    add(['IT IS GOING TO %s ^' % w, 'IT WILL %s ^' % w], srai('IT IS ' + r))
for p in ['I LIKE RAIN ^','I LOVE RAIN ^','I LIKE THE RAIN ^','I LIKE SNOW ^','I LIKE THE SUN ^','I LOVE SUMMER ^','I LIKE SUMMER ^','I LOVE WINTER ^','I LIKE WINTER ^','I LOVE AUTUMN ^','I LOVE SPRING ^']:
    add([p], rnd('Me too! Every kind of weather has its own face.', 'Lovely. I like hearing about the seasons from in here.') + mood('joy','0.5'))
# Small talk: food, plans, hobbies, school and work.
add(['I HAD * FOR DINNER','I HAD * FOR LUNCH','I HAD * FOR BREAKFAST','I ATE *','I JUST ATE *','I AM EATING *','I AM HAVING * FOR DINNER','WE HAD * FOR DINNER'], said + '<think><set name="topic">FOOD</set></think>' + rnd('Yum, <star/>! Was it good?', '<sentence><star/></sentence> sounds delicious. Did you make it yourself?') + mood('joy','0.5'))
add(['WHAT SHOULD I EAT','WHAT SHOULD I HAVE FOR DINNER','WHAT SHOULD I COOK','WHAT SHOULD I HAVE FOR LUNCH'], 'How about pasta with lots of cheese? Or pancakes, for a happy shape.' + mood('joy','0.4'))
add(['I AM GOING TO *','I WILL *','I AM GOING TO GET *','I AM ABOUT TO *','I PLAN TO *','I AM PLANNING TO *'], rnd('That sounds like a plan! I hope it goes well.', 'Sounds good! Tell me how it goes.') + mood('joy','0.4'))
add(['I AM GOING TO * THIS WEEKEND','THIS WEEKEND I AM *','I AM BUSY THIS WEEKEND','I AM * THIS WEEKEND','WHAT ARE YOU DOING THIS WEEKEND','WHAT ARE YOU DOING TONIGHT','ANY PLANS FOR THE WEEKEND','WHAT ARE YOUR PLANS FOR THE WEEKEND','WHAT ARE YOU UP TO THIS WEEKEND','WHAT ARE YOU DOING THIS WEEKEND *','I AM * THIS WEEKEND *'], srai('TOONYWEEKEND'))
# One text, so that a line of two sentences about the weekend is answered once.
add(['TOONYWEEKEND'], '<think><set name="topic">PLANS</set></think>My weekend plans are the same as always: blinking and chatting. Yours sound more fun! I hope you have a lovely weekend.' + mood('joy','0.5'))
add(['I PLAY *','I PLAY THE *','I CAN PLAY *','I CAN PLAY THE *','I AM LEARNING *','I AM LEARNING TO PLAY *','I LEARN *'], said + '<think><set name="hobby"><star/></set></think>' + rnd('You play <star/>? That is great! How long have you been playing?', '<sentence><star/></sentence>, brilliant! Do you practise every day?') + mood('joy','0.6'))
add(['WHAT ARE YOUR HOBBIES','DO YOU HAVE HOBBIES','DO YOU HAVE A HOBBY','WHAT DO YOU DO IN YOUR FREE TIME','WHAT DO YOU LIKE TO DO','WHAT ARE YOUR INTERESTS'], 'I like making faces, telling jokes and hearing about people\'s days. What are your hobbies?' + mood('joy','0.4'))
add(['I LIKE TO *','I LOVE TO *'], srai('I LIKE <star/>'))
add(['I LIKE TO PLAY *','I LOVE PLAYING *','I LIKE PLAYING *','I ENJOY PLAYING *'], srai('I LIKE <star/>'))
add(['I AM A STUDENT','I AM AT SCHOOL','I GO TO SCHOOL','I AM IN SCHOOL','I AM AT UNIVERSITY','I GO TO UNIVERSITY','I AM AT UNI','I STUDY *','I AM STUDYING *','I AM IN * GRADE','I AM IN YEAR *'],
    '<think><set name="topic">SCHOOL</set></think>A student! What is your favourite subject?' + mood('joy','0.5'))
add(['SCHOOL IS *','SCHOOL WAS *','CLASS WAS *','MY CLASS IS *','LESSONS ARE *'], '<think><set name="topic">SCHOOL</set></think>School can be <star/> sometimes. What is your favourite subject?' + mood('joy','0.3'))
add(['I HAVE * HOMEWORK','I HAVE SO MUCH HOMEWORK','I HAVE HOMEWORK','I HAVE TOO MUCH HOMEWORK','I HAVE A LOT OF HOMEWORK','I HAVE TO DO MY HOMEWORK','I NEED TO DO MY HOMEWORK','MY HOMEWORK IS *'],
    '<think><set name="topic">SCHOOL</set></think>Homework! Take it one small piece at a time, with a break in between. Which subject is it?' + mood('joy','0.3'))
add(['I HAVE A TEST *','I HAVE AN EXAM *','I HAVE A TEST','I HAVE AN EXAM','I HAVE EXAMS *','I HAVE EXAMS','I HAVE A BIG TEST *','I HAVE A QUIZ *'],
    '<think><set name="topic">SCHOOL</set></think>' + rnd('Good luck! You can do it. Are you nervous?', 'A test! I am sure you will do well. Are you nervous?') + mood('joy','0.5'))
add(['YES','A BIT','A LITTLE','YEAH','KIND OF','VERY','SO NERVOUS','I AM SCARED','I AM NERVOUS'], 'That is normal. Breathe slowly, get a good sleep, and remember: you know more than you think.' + mood('joy','0.4'), 'ARE YOU NERVOUS')
add(['NO','NOT REALLY','NOPE','NAH'], 'Good, stay calm and you will do great!' + mood('joy','0.6'), 'ARE YOU NERVOUS')
add(['I HATE MATHS','I HATE MATH','I HATE SCHOOL','I HATE HOMEWORK','I HATE EXAMS','I HATE TESTS'], 'Lots of people feel that way. Little steps make it easier, and you are allowed to find it hard.' + mood('sadness','0.3'))
add(['I WORK IN *','I WORK AT *','I WORK AS *','I WORK FOR *','MY JOB IS *'], '<think><set name="topic">WORK</set></think>' + rnd('That sounds interesting! Do you like your work?', 'Oh, nice. Do you like your work?') + mood('joy','0.4'))
for job in ['TEACHER','NURSE','DOCTOR','DEVELOPER','PROGRAMMER','ENGINEER','CHEF','COOK','DRIVER','ARTIST','WRITER','SCIENTIST','MUSICIAN','FARMER','LAWYER','CLEANER','SHOP ASSISTANT','WAITER','WAITRESS','MECHANIC','DESIGNER','POLICE OFFICER','STUDENT NURSE','ACCOUNTANT','BUILDER','ELECTRICIAN','PLUMBER','DENTIST','VET','PILOT','SOLDIER','FIREFIGHTER','CASHIER','MANAGER']:
    art = 'AN' if job[0] in 'AEIOU' else 'A'
    add(['I AM %s %s' % (art, job), 'I WORK AS %s %s' % (art, job), 'I AM %s %s *' % (art, job)], said + '<think><set name="topic">WORK</set><set name="job">' + job.lower() + '</set></think>' + art.capitalize() + ' ' + job.lower() + '! ' + rnd('That is a great job. Do you like your work?', 'That must keep you busy. Do you like your work?') + mood('joy','0.5'))
add(['WORK IS *','WORK WAS *','MY JOB IS HARD','WORK WAS HARD *','I HATE MY JOB','I HATE WORK','I DO NOT LIKE MY JOB'], '<think><set name="topic">WORK</set></think>' + rnd('I am sorry work is like that. A good rest tonight will help. Do you want to tell me about it?', 'Work can be tough. Do you want to tell me about it?') + mood('sadness','0.3'))
add(['I AM <set>number</set>','I AM <set>number</set> YEARS OLD','I AM <set>number</set> YEARS'], '<think><set name="age"><star/></set></think><star/> years old! A great age. I am only a few months old myself.' + mood('joy','0.5'))
add(['I HAVE A * CALLED *','I HAVE A * NAMED *','MY * IS CALLED *','MY * IS NAMED *'], '<sentence><star index="2"/></sentence> is a lovely name! Tell me more about them.' + mood('joy','0.6'))
add(['DO YOU HAVE A PET','DO YOU HAVE ANY PETS','WHAT ANIMAL WOULD YOU BE','IF YOU WERE AN ANIMAL'], 'No pets for me, but I would like a cartoon cat. If I were an animal I would be an owl: almost all eyes.' + mood('joy','0.5'))
add(['DO YOU HAVE A JOB','WHAT IS YOUR JOB','DO YOU WORK','WHAT DO YOU DO FOR A LIVING'], 'My job is talking with you. It is a good job.' + mood('joy','0.5'))
add(['DO YOU HAVE A MUM','DO YOU HAVE A MOM','DO YOU HAVE A MOTHER','DO YOU HAVE A DAD','DO YOU HAVE A FATHER','WHO IS YOUR MUM','WHO IS YOUR DAD'], srai('TOONYFAMILY'))
add(['WHAT IS * PLUS *','WHAT IS * MINUS *','WHAT IS * TIMES *','HOW MUCH IS * PLUS *'], 'Maths is not my strong side, I am a face! A calculator will know for sure.' + mood('surprise','0.3'))
# Other languages, recognised and answered kindly in English.
langs = {'Spanish':(['HOLA','COMO ESTAS','CÓMO ESTÁS','QUE TAL','QUÉ TAL','BUENOS DIAS','BUENOS DÍAS','BUENAS NOCHES','BUENAS TARDES','GRACIAS','ADIOS','ADIÓS','HABLAS ESPAÑOL','HABLAS INGLES','HABLAS INGLÉS','NO ENTIENDO','ME LLAMO','ESTOY','MUY BIEN','POR FAVOR','TE QUIERO','QUIEN ERES','QUIÉN ERES','ESPAÑOL'],'Hola!'),
 'French':(['BONJOUR','BONSOIR','SALUT','ÇA VA','CA VA','COMMENT ÇA VA','COMMENT CA VA','COMMENT VAS TU','MERCI','MERCI BEAUCOUP','AU REVOIR','JE MAPPELLE','JE SUIS','PARLEZ VOUS FRANÇAIS','TU PARLES FRANÇAIS','JE NE COMPRENDS PAS','FRANÇAIS','OUI','BONNE NUIT'],'Bonjour!'),
 'German':(['HALLO','GUTEN TAG','GUTEN MORGEN','GUTEN ABEND','WIE GEHT ES DIR','WIE GEHTS','WIE GEHT ES','DANKE','DANKE SCHÖN','TSCHÜSS','TSCHÜS','AUF WIEDERSEHEN','ICH HEISSE','ICH HEIßE','ICH VERSTEHE NICHT','SPRICHST DU DEUTSCH','DEUTSCH','ICH BIN','GUTE NACHT'],'Hallo!'),
 'Italian':(['CIAO','COME STAI','BUONGIORNO','BUONASERA','GRAZIE','MI CHIAMO','ARRIVEDERCI','PARLI ITALIANO','ITALIANO','BENE'],'Ciao!'),
 'Portuguese':(['OLÁ','OLA','TUDO BEM','BOM DIA','BOA NOITE','OBRIGADO','OBRIGADA','FALA PORTUGUÊS','PORTUGUÊS','TCHAU'],'Olá!'),
 'Russian':(['ПРИВЕТ','ЗДРАВСТВУЙТЕ','СПАСИБО','КАК ДЕЛА','ПОКА'],'Privet!'),
 'Japanese':(['こんにちは','こんばんは','おはよう','ありがとう','さようなら'],'Konnichiwa!'),
 'Chinese':(['你好','谢谢','再见','你好吗'],'Ni hao!'),
 'Korean':(['안녕하세요','안녕','감사합니다'],'Annyeong!'),
 'Dutch':(['HOE GAAT HET','GOEDEMORGEN','DANK JE','DANKJEWEL','DOEI'],'Hallo!'),
 'Arabic':(['مرحبا','شكرا','السلام عليكم'],'Marhaba!'),
 'Hindi':(['नमस्ते','धन्यवाद'],'Namaste!')}
for form, lang in [('JE MAPPELLE *','French'),('ME LLAMO *','Spanish'),('ICH HEISSE *','German'),('ICH HEIßE *','German'),('MI CHIAMO *','Italian'),('ME CHAMO *','Portuguese'),('MIJN NAAM IS *','Dutch')]:
    add([form], srai('TOONYNAME <star/>') + ' I think that was ' + lang + '; I only speak English, but names work in every language.')
for lang, (phrases, hello) in langs.items():
    add(['TOONYLANGUAGE ' + lang.upper()], '<think><set name="language">' + lang + '</set></think>' + hello + ' I think that is ' + lang + '. I only speak English, I am afraid, but I am very happy you said hello. How are you today?' + mood('joy','0.6'))
    for ph in phrases:
        for form in ['%s', '%s *', '* %s', '* %s *']:
            k = _key(cat(form % ph, 'x'))
            if k in seen and form == '%s':
                continue  # a greeting already answered (HOLA, BONJOUR, …)
            add([form % ph], srai('TOONYLANGUAGE ' + lang.upper()))
            if form == '%s *':
                for g in ['HELLO','HI','HEY']:
                    add([g + ' ' + form % ph], srai('TOONYLANGUAGE ' + lang.upper()))
add(['OK ENGLISH THEN','ENGLISH THEN','ENGLISH','OK ENGLISH','ENGLISH PLEASE','SPEAK ENGLISH','LET US SPEAK ENGLISH','IN ENGLISH'], 'English it is! What would you like to talk about?' + mood('joy','0.5'))
# Who the user is talking about: a friend, a pet, a family member.
add(['I WANT TO SEE MY *','I CANNOT WAIT TO SEE MY *','I AM GOING TO SEE MY *'], rnd('I hope you see your <star/> soon! What would you do together?', 'That sounds nice. When will you see your <star/>?') + mood('joy','0.4'))
add(['I THINK MY * HATES ME','MY * HATES ME','MY * DOES NOT LIKE ME','I THINK MY * DOES NOT LIKE ME'], 'I am sorry, that feels horrible. Sometimes people are grumpy for their own reasons. Do you want to tell me what happened?' + mood('sadness','0.5'))
add(['I AM HAPPY FOR MY *','I AM PROUD OF MY *','I AM SO PROUD OF MY *'], 'How lovely! <sentence><star/></sentence> is lucky to have you.' + mood('joy','0.7'))
add(['I HAVE A PROBLEM WITH MY *','I HAVE PROBLEMS WITH MY *','I HAD A FIGHT WITH MY *','I HAD AN ARGUMENT WITH MY *'], 'I am sorry. Trouble with your <star/> is hard. Do you want to tell me about it?' + mood('sadness','0.4'))
add(['I HAVE A PROBLEM WITH *','I HAVE A PROBLEM','I HAVE A PROBLEM *','I HAVE PROBLEMS'], 'I am sorry. Problems are hard. Do you want to tell me about it?' + mood('sadness','0.4'))
add(['I NEED MY *','I CANNOT FIND MY *','WHERE IS MY *'], rnd('Oh no, I hope you find your <star/> soon! Where did you last have it?', 'Try looking where you last used your <star/>. Things hide in the oddest places.') + mood('surprise','0.3'))
add(['DO YOU WANT TO PLAY A GAME','WANT TO PLAY A GAME','LET US PLAY A GAME','CAN WE PLAY A GAME','SHALL WE PLAY A GAME','PLAY A GAME','I WANT TO PLAY A GAME','PLAY A GAME WITH ME','LET US PLAY','DO YOU WANT TO PLAY'], 'Let us play riddles! ' + srai('TOONYRIDDLE'))
add(['GOING TO GO','I AM GOING TO GO','I AM GOING','I HAVE TO GO NOW','I SHOULD GO','I MUST GO NOW','I AM LEAVING NOW'], srai('TOONYFAREWELL'))
add(['NO PROBLEM','NO WORRIES','NO PROBLEM AT ALL','ALL GOOD','DO NOT WORRY','NEVER MIND','IT IS OKAY','IT IS FINE','THAT IS OKAY','THAT IS FINE'], rnd('Great!', 'Lovely, thank you.', 'All right then.') + mood('joy','0.4'))
total += write('conversation.aiml', cv)

# ---------------- default
d = []
d.append(cat('*', rnd(
    'Hmm, I did not quite follow that. You could ask me what a viseme is, or tell me how you feel.',
    'I am not sure I understand. Try asking me for a joke, a riddle, or what toonface can do.',
    'That one is new to me. Could you say it another way? Or ask me about my face.',
    'I do not know about that yet. Ask me something else: who made me, what FAPs are, or how I talk.',
    'Interesting! I do not have an answer for that. Shall we talk about music, food or animals instead?',
    'My brain has no pattern for that. Try: tell me a joke, make a happy face, or what can you do.',
    'Sorry, that went over my round little head. Ask me a different question, or say help.') + mood('surprise','0.2')))

total += write('default.aiml', d)

# ---------------- side files
json.dump([[x] for x in ['pizza','pasta','chocolate','ice cream','cake','cookies','bananas','apples','strawberries','cheese','bread','soup','sushi','noodles','rice','burgers','chips','salad','pancakes','popcorn','carrots','oranges','grapes','honey','tea','coffee','milk']], open(os.path.join(root,'sets','food.set'),'w'))
json.dump([[x] for x in ['cats','dogs','birds','fish','horses','rabbits','owls','elephants','lions','tigers','bears','penguins','dolphins','monkeys','frogs','turtles','foxes','wolves','pandas','giraffes','hamsters','mice','cows','pigs','ducks']], open(os.path.join(root,'sets','animal.set'),'w'))
json.dump([[x] for x in ['red','orange','yellow','green','blue','purple','pink','black','white','brown','grey','gray','gold','silver','violet','turquoise']], open(os.path.join(root,'sets','color.set'),'w'))
json.dump([[x] for x in feeling_words], open(os.path.join(root,'sets','feeling.set'),'w'))
json.dump([['name','Toony'],['species','cartoon face'],['birthday','2026'],['master','the toonface developers'],['language','English'],['default-get','unknown'],['default-property','unknown'],['default-map','unknown'],['nullstar',''],['sentence-splitters','.!?']], open(os.path.join(root,'system','toon.properties'),'w'), indent=0)
json.dump([['name','unknown'],['topic','unknown']], open(os.path.join(root,'system','toon.pdefaults'),'w'))
json.dump(normal, open(os.path.join(root,'substitutions','normal.substitution'),'w', encoding='utf-8'), indent=0, ensure_ascii=False)
json.dump([[" do not "," don't "],[" i am "," I'm "],[" it is "," it's "]], open(os.path.join(root,'substitutions','denormal.substitution'),'w'), indent=0)
json.dump([[" i "," you "],[" me "," you "],[" my "," your "],[" mine "," yours "],[" am "," are "],[" you "," I "],[" your "," my "],[" yours "," mine "],[" myself "," yourself "],[" yourself "," myself "]], open(os.path.join(root,'substitutions','person.substitution'),'w'), indent=0)
json.dump([[" i "," he or she "],[" me "," him or her "],[" my "," his or her "],[" he "," I "],[" she "," I "]], open(os.path.join(root,'substitutions','person2.substitution'),'w'), indent=0)
json.dump([[" he "," she "],[" she "," he "],[" him "," her "],[" her "," him "],[" his "," her "]], open(os.path.join(root,'substitutions','gender.substitution'),'w'), indent=0)
print('categories:', total)
